tauwalk_module(affordance
  SOURCES affordance.cc obstacle_verdicts.cc
  DEPENDS tauwalk::core tauwalk::body tauwalk::world tauwalk::perception tauwalk::record)
