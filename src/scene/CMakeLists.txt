tauwalk_module(scene
  SOURCES scene_desc.cc scene_loader.cc builtin_scenes.cc
  DEPENDS tauwalk::core
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)
