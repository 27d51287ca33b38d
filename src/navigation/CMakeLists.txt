# Recast/Detour from Debian's librecast-dev (no CMake config of its own): cmake/FindRecastNavigation.
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
find_package(RecastNavigation REQUIRED COMPONENTS Recast Detour DetourCrowd)
find_package(Threads REQUIRED)

tauwalk_module(navigation
  SOURCES footprint.cc navmesh.cc navmesh_config.cc route_follower.cc route_search.cc
          tile_builder.cc
  DEPENDS tauwalk::core tauwalk::world
  PRIVATE_DEPENDS RecastNavigation::Recast RecastNavigation::Detour Threads::Threads)
