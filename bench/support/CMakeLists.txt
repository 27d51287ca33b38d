# What `tauwalk bench` measures and draws, as a library the CLI links: the same crowd stepped by
# tauwalk and by DetourCrowd on the very mesh tauwalk routes on (loaded from its Detour tiles),
# judged by one quality meter; the growth sweeps and their plot. The CLI parses and prints.
add_library(tauwalk_bench_support STATIC crowd_compare.cc growth_plot.cc growth_sweep.cc)
add_library(tauwalk::bench_support ALIAS tauwalk_bench_support)
target_include_directories(tauwalk_bench_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(tauwalk_bench_support PUBLIC cxx_std_20)
target_link_libraries(tauwalk_bench_support
  PUBLIC tauwalk::core tauwalk::scene
  PRIVATE tauwalk::world tauwalk::navigation tauwalk::body tauwalk::sim tauwalk::report fmt::fmt
          RecastNavigation::DetourCrowd)
tauwalk_warnings(tauwalk_bench_support)
