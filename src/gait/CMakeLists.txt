tauwalk_module(gait
  SOURCES swing.cc footstep_planner.cc crossing_tracker.cc
  DEPENDS tauwalk::core tauwalk::body tauwalk::world tauwalk::perception tauwalk::record)
