tauwalk_test(animation_test
  SOURCES skeleton_test.cc forward_kinematics_test.cc
  DEPENDS tauwalk::animation)

# Full-body poses from real runs: feet on their footsteps, no skate, legs never hyperextended.
tauwalk_test(animation_pose_test
  SOURCES pose_synthesis_test.cc
  DEPENDS tauwalk::tauwalk nlohmann_json::nlohmann_json)
