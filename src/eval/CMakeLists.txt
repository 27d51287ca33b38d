tauwalk_module(eval
  SOURCES metrics.cc animation_metrics.cc
  DEPENDS tauwalk::core tauwalk::world tauwalk::sim tauwalk::gait tauwalk::animation)
