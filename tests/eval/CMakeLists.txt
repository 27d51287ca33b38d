tauwalk_test(eval_test
  SOURCES gait_figures_test.cc crossings_test.cc contacts_test.cc run_metrics_test.cc
          root_at_test.cc
  DEPENDS tauwalk::eval)
