tauwalk_module(io
  SOURCES json_format.cc trace_json.cc metrics_json.cc output_dir.cc bvh.cc gltf.cc
          chart.cc report_html.cc report_parts.cc report_side_view.cc report_timeline.cc
  DEPENDS tauwalk::core tauwalk::world tauwalk::record tauwalk::eval tauwalk::animation tauwalk::gait
          tauwalk::perception
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF fmt::fmt)
