tauwalk_module(core
  SOURCES assert.cc result.cc
  DEPENDS Eigen3::Eigen)
