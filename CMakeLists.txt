cmake_minimum_required(VERSION 3.25)
project(tauwalk VERSION 0.1.0 LANGUAGES CXX)

option(TAUWALK_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TAUWALK_BUILD_APPS "Build the tauwalk command-line tool" ON)
option(TAUWALK_WERROR "Treat compiler warnings as errors" OFF)
option(TAUWALK_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
find_package(benchmark CONFIG QUIET)
option(TAUWALK_BUILD_BENCH "Build the Google Benchmark programs in bench/ (on when found)"
       ${benchmark_FOUND})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(fmt REQUIRED CONFIG)  # report.html's number formatting (io), and the CLI.
find_package(Threads REQUIRED)     # The navmesh build and the crowd's steps (std::thread).

include(cmake/TauwalkModule.cmake)

add_subdirectory(src)
if(TAUWALK_BUILD_APPS)
  find_package(CLI11 REQUIRED CONFIG)
  # `tauwalk view`'s web server: Debian's cpp-httplib, a compiled library found by pkg-config.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  add_subdirectory(bench/support)
  add_subdirectory(apps)
endif()
if(TAUWALK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED CONFIG)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(TAUWALK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
