tauwalk_module(eval
  SOURCES metrics.cc animation_metrics.cc steerbench.cc realism.cc trajectories.cc
          crowd_measures.cc crowd_reference.cc
  DEPENDS tauwalk::core tauwalk::scene tauwalk::world tauwalk::record tauwalk::gait tauwalk::animation
          tauwalk::affordance
  PRIVATE_DEPENDS fmt::fmt)
