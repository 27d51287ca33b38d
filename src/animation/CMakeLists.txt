tauwalk_module(animation
  SOURCES skeleton.cc forward_kinematics.cc pose_synthesis.cc
  DEPENDS tauwalk::core tauwalk::body tauwalk::world tauwalk::record tauwalk::gait Eigen3::Eigen)
