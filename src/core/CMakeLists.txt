tauwalk_module(core
  SOURCES assert.cc number_text.cc range_check.cc result.cc
  DEPENDS Eigen3::Eigen)
