tauwalk_module(steering
  SOURCES steering.cc social.cc among_others.cc
  DEPENDS tauwalk::core tauwalk::body tauwalk::world)
