# Google Benchmark programs (TAUWALK_BUILD_BENCH). Build a Release tree and run, e.g.
#   build/release/bench/navmesh_bench --benchmark_min_time=2
find_package(benchmark CONFIG REQUIRED)
# The maps come from SteerSuite's cases (TAUWALK_STEERSUITE_DIR, cmake/TauwalkModule.cmake), read by
# the scene module.
add_executable(navmesh_bench navmesh_bench.cc)
target_compile_definitions(navmesh_bench PRIVATE
    TAUWALK_STEERSUITE_DIR="${TAUWALK_STEERSUITE_DIR}")
target_link_libraries(navmesh_bench PRIVATE tauwalk::navigation tauwalk::world tauwalk::scene
                                            benchmark::benchmark)
tauwalk_warnings(navmesh_bench)

add_executable(crowd_bench crowd_bench.cc)
target_link_libraries(crowd_bench PRIVATE tauwalk::sim tauwalk::scene tauwalk::world
                                          benchmark::benchmark)
tauwalk_warnings(crowd_bench)

add_executable(pose_bench pose_bench.cc)
target_link_libraries(pose_bench PRIVATE tauwalk::animation tauwalk::sim tauwalk::scene
                                         tauwalk::world benchmark::benchmark)
tauwalk_warnings(pose_bench)
