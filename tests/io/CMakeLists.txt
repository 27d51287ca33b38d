# Links without the simulation: only the output folder writer.
tauwalk_test(io_output_dir_test
  SOURCES output_dir_test.cc
  DEPENDS tauwalk::io)

# trace.json and metrics.json from a run and metrics built by hand (needs world, sim and eval).
tauwalk_test(io_json_test
  SOURCES io_test_data.cc trace_json_test.cc metrics_json_test.cc
  DEPENDS tauwalk::io tauwalk::world tauwalk::sim tauwalk::eval nlohmann_json::nlohmann_json)

# BVH writer and reader; the reference checker (shared/tools/bvhcheck.py) reads what we write.
tauwalk_test(io_bvh_test
  SOURCES bvh_test.cc
  DEPENDS tauwalk::io tauwalk::animation nlohmann_json::nlohmann_json)

# The glb writer, read back with tinygltf (fixtures shared with the consumer tests).
tauwalk_test(io_gltf_test
  SOURCES gltf_test.cc
  DEPENDS tauwalk::io tauwalk::world tauwalk::scene TinyGLTF::TinyGLTF)

# trajectories.csv and metrics.json's crowd object from hand-made records.
tauwalk_test(io_trajectories_test
  SOURCES trajectories_csv_test.cc
  DEPENDS tauwalk::io tauwalk::eval nlohmann_json::nlohmann_json)
