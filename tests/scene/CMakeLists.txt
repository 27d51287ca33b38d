tauwalk_test(scene_test
  SOURCES scene_desc_test.cc scene_loader_test.cc scene_validation_test.cc scene_writer_test.cc
          builtin_scenes_test.cc steersuite_loader_test.cc experiment_scenes_test.cc
  DEPENDS tauwalk::scene)
