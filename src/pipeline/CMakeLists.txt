tauwalk_module(pipeline
  SOURCES run.cc
  DEPENDS tauwalk::core tauwalk::scene tauwalk::world tauwalk::record tauwalk::sim tauwalk::animation
          tauwalk::eval tauwalk::io tauwalk::report)
