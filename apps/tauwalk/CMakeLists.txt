# The `tauwalk` command. main.cc parses the command line; each subcommand has its own file.
add_executable(tauwalk_cli
  main.cc
  run_command.cc
  validate_command.cc
  scene_command.cc
  realism_command.cc
  view_command.cc
  served_files.cc
  progress_bar.cc
  bench_command.cc
  experiments_command.cc
  experiment_plot.cc
  scene_input.cc
  summary.cc
  diagnostics.cc
  file_bytes.cc
  actor_selection.cc)
set_target_properties(tauwalk_cli PROPERTIES OUTPUT_NAME tauwalk)
# The viewer's page and three.js (viewer/node_modules, from scripts/setup.sh) are served from the
# source tree; TAUWALK_VIEWER_DIR or --viewer-dir point elsewhere.
target_compile_definitions(tauwalk_cli PRIVATE TAUWALK_VERSION="${PROJECT_VERSION}"
                                               TAUWALK_VIEWER_DIR="${PROJECT_SOURCE_DIR}/viewer")
target_link_libraries(tauwalk_cli PRIVATE tauwalk::tauwalk CLI11::CLI11 fmt::fmt
                                          nlohmann_json::nlohmann_json
                                          PkgConfig::HTTPLIB Threads::Threads
                                          tauwalk::bench_support)
tauwalk_warnings(tauwalk_cli)
