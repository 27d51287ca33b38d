tauwalk_test(perception_test SOURCES perception_test.cc DEPENDS tauwalk::perception)
