tauwalk_module(eval
  SOURCES metrics.cc
  DEPENDS tauwalk::core tauwalk::world tauwalk::sim tauwalk::gait)
