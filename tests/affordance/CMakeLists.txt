tauwalk_test(affordance_test SOURCES affordance_test.cc obstacle_verdicts_test.cc
             DEPENDS tauwalk::affordance tauwalk::gait tauwalk::perception tauwalk::world)
