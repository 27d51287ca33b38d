find_package(tinyxml2 CONFIG REQUIRED)

tauwalk_module(scene
  SOURCES scene_desc.cc scene_loader.cc file_text.cc scene_validation.cc scene_writer.cc
          builtin_scenes.cc experiment_scenes.cc name_numbers.cc
          json_reader.cc footprint.cc steersuite_loader.cc steersuite_placement.cc
  DEPENDS tauwalk::core
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
# The random placements of SteerSuite regions must be the same bytes on every platform: no fused
# multiply-adds (which some targets would use for a·b + c), only IEEE-rounded + − × ÷ √.
set_source_files_properties(steersuite_placement.cc steersuite_loader.cc
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
