tauwalk_module(affordance
  SOURCES affordance.cc
  DEPENDS tauwalk::core tauwalk::body tauwalk::perception tauwalk::record)
