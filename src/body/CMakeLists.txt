tauwalk_module(body
  SOURCES body.cc
  DEPENDS tauwalk::core tauwalk::scene)
