# One library target per module: tauwalk_<name>, aliased tauwalk::<name>.
# Public headers live in include/tauwalk/<name>/, private sources in src/<name>/.
function(tauwalk_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast)
  if(TAUWALK_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(TAUWALK_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# tauwalk_module(NAME SOURCES a.cc b.cc DEPENDS tauwalk::core ... PRIVATE_DEPENDS ...)
function(tauwalk_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(tauwalk_${name} STATIC ${ARG_SOURCES})
  add_library(tauwalk::${name} ALIAS tauwalk_${name})
  target_include_directories(tauwalk_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include
                                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_features(tauwalk_${name} PUBLIC cxx_std_20)
  target_link_libraries(tauwalk_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  tauwalk_warnings(tauwalk_${name})
endfunction()

# What tests and benchmarks read from outside the tree (README.md, "Tests that need files from
# outside the tree"). Each is taken, when configuring, from the environment variable of its name,
# else kept from the cache, else the default beside the project; the tests read the variable again
# when they run (tests/support/external_data.h), so it can also be set for one ctest run.
#   TAUWALK_SHARED_DIR      the project's shared folder (the reference checkers in tools/): ../shared
#   TAUWALK_STEERSUITE_DIR  SteerSuite's test cases (scripts/get_steersuite_cases.sh DIR fetches
#                           them): ${TAUWALK_SHARED_DIR}/scenarios/steersuite
function(tauwalk_external_dir variable default description)
  if(NOT "$ENV{${variable}}" STREQUAL "")
    get_filename_component(dir "$ENV{${variable}}" ABSOLUTE BASE_DIR "${PROJECT_SOURCE_DIR}")
    set(${variable} "${dir}" CACHE PATH "${description}" FORCE)
  elseif(NOT ${variable})
    get_filename_component(dir "${default}" ABSOLUTE)
    set(${variable} "${dir}" CACHE PATH "${description}" FORCE)
  endif()
endfunction()
tauwalk_external_dir(TAUWALK_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared"
                     "The project's shared folder: the reference checkers in tools/")
tauwalk_external_dir(TAUWALK_STEERSUITE_DIR "${TAUWALK_SHARED_DIR}/scenarios/steersuite"
                     "SteerSuite's test cases (scripts/get_steersuite_cases.sh DIR)")

# tauwalk_test(NAME SOURCES a_test.cc DEPENDS tauwalk::x)
function(tauwalk_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} tauwalk_test_support GTest::gtest
                                        GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
      TAUWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      TAUWALK_SHARED_DIR="${TAUWALK_SHARED_DIR}"
      TAUWALK_STEERSUITE_DIR="${TAUWALK_STEERSUITE_DIR}")
  tauwalk_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
