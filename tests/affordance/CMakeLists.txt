tauwalk_test(affordance_test SOURCES affordance_test.cc DEPENDS tauwalk::affordance tauwalk::gait)
