tauwalk_test(steering_test SOURCES steering_test.cc social_test.cc among_others_test.cc
             crowd_step_test.cc
             DEPENDS tauwalk::steering tauwalk::body)
