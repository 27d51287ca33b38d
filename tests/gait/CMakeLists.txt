tauwalk_test(gait_test SOURCES footstep_planner_test.cc swing_test.cc DEPENDS tauwalk::gait)
