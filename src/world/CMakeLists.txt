tauwalk_module(world
  SOURCES obstacle.cc world.cc
  DEPENDS tauwalk::core tauwalk::scene)
