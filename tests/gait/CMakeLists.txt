tauwalk_test(gait_test SOURCES footstep_planner_test.cc swing_test.cc crossing_tracker_test.cc
             DEPENDS tauwalk::gait tauwalk::world tauwalk::perception)
