tauwalk_module(io
  SOURCES json_format.cc trace_json.cc metrics_json.cc output_dir.cc bvh.cc gltf.cc
          trajectories_csv.cc
  DEPENDS tauwalk::core tauwalk::world tauwalk::record tauwalk::eval tauwalk::animation
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF fmt::fmt)
