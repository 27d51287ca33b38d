tauwalk_test(body_test SOURCES body_test.cc DEPENDS tauwalk::body)
