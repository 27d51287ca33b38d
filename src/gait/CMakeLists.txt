tauwalk_module(gait
  SOURCES swing.cc footstep_planner.cc
  DEPENDS tauwalk::core tauwalk::body tauwalk::world tauwalk::record)
