tauwalk_test(eval_test
  SOURCES gait_figures_test.cc crossings_test.cc contacts_test.cc run_metrics_test.cc
          root_at_test.cc steerbench_test.cc realism_test.cc crowd_measures_test.cc
  DEPENDS tauwalk::eval)

# Figures measured on posed clips built by hand (needs the animation skeleton).
tauwalk_test(eval_animation_test
  SOURCES animation_metrics_test.cc
  DEPENDS tauwalk::eval tauwalk::animation)
