tauwalk_test(world_test SOURCES obstacle_test.cc world_test.cc DEPENDS tauwalk::world)
