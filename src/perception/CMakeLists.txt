tauwalk_module(perception
  SOURCES perception.cc
  DEPENDS tauwalk::core tauwalk::world)
