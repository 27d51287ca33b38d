# The `tauwalk` command. main.cc parses the command line; each subcommand has its own file.
add_executable(tauwalk_cli
  main.cc
  run_command.cc
  validate_command.cc
  scene_command.cc
  realism_command.cc
  scene_input.cc
  summary.cc
  diagnostics.cc)
set_target_properties(tauwalk_cli PROPERTIES OUTPUT_NAME tauwalk)
target_compile_definitions(tauwalk_cli PRIVATE TAUWALK_VERSION="${PROJECT_VERSION}")
target_link_libraries(tauwalk_cli PRIVATE tauwalk::tauwalk CLI11::CLI11 fmt::fmt
                                          nlohmann_json::nlohmann_json)
tauwalk_warnings(tauwalk_cli)
