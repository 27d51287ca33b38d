tauwalk_test(sim_test SOURCES simulation_test.cc crowd_test.cc DEPENDS tauwalk::tauwalk)
