tauwalk_module(steering
  SOURCES steering.cc
  DEPENDS tauwalk::core tauwalk::body tauwalk::world)
