tauwalk_module(scene
  SOURCES scene_desc.cc scene_loader.cc scene_validation.cc scene_writer.cc builtin_scenes.cc
          json_reader.cc footprint.cc number_text.cc
  DEPENDS tauwalk::core
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
