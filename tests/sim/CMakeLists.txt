tauwalk_test(sim_test SOURCES simulation_test.cc crowd_test.cc walker_phases_test.cc crowd_flow_test.cc
             DEPENDS tauwalk::tauwalk)
# Its own program: it replaces the global operator new to count the allocations.
tauwalk_test(sim_alloc_test SOURCES crowd_alloc_test.cc DEPENDS tauwalk::tauwalk
             tauwalk_counting_allocator)
