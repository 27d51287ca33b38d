# The whole run as a library call: a scene to an output folder, its files read back.
tauwalk_test(pipeline_test
  SOURCES run_test.cc
  DEPENDS tauwalk::pipeline tauwalk::scene tauwalk::io nlohmann_json::nlohmann_json)
