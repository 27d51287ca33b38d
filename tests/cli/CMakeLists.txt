# Runs the built `tauwalk` binary as a user would, each test in a fresh folder.
if(TARGET tauwalk_cli)
  tauwalk_test(cli_test
    SOURCES cli_runner.cc usage_test.cc run_command_test.cc validate_command_test.cc
            bad_scene_test.cc scene_command_test.cc realism_command_test.cc
            steersuite_command_test.cc view_command_test.cc bench_command_test.cc
            experiments_command_test.cc
            served_files_test.cc ${PROJECT_SOURCE_DIR}/apps/tauwalk/served_files.cc
            progress_bar_test.cc ${PROJECT_SOURCE_DIR}/apps/tauwalk/progress_bar.cc
            actor_selection_test.cc ${PROJECT_SOURCE_DIR}/apps/tauwalk/actor_selection.cc
    DEPENDS tauwalk::scene nlohmann_json::nlohmann_json fmt::fmt)
  # The command's own small parts, tested without running it.
  target_include_directories(cli_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/tauwalk)
  target_compile_definitions(cli_test PRIVATE TAUWALK_CLI="$<TARGET_FILE:tauwalk_cli>")
  add_dependencies(cli_test tauwalk_cli)
endif()
