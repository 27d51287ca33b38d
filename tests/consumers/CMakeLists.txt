# Real consumers of our exports: the Khronos glTF-Validator (node, tools/consumers/node_modules) and
# Blender's BVH and glTF importers. scripts/setup.sh installs them; a test skips, saying so, when one
# is missing.
find_program(TAUWALK_NODE node)
find_program(TAUWALK_BLENDER blender)
foreach(var TAUWALK_NODE TAUWALK_BLENDER)
  if(NOT ${var})
    set(${var} "")
  endif()
endforeach()

tauwalk_test(consumers_test
  SOURCES consumer_runner.cc gltf_validator_test.cc blender_bvh_test.cc blender_gltf_test.cc
  DEPENDS tauwalk::io tauwalk::world tauwalk::scene tauwalk::body tauwalk::animation)
target_compile_definitions(consumers_test PRIVATE
    TAUWALK_CONSUMERS_DIR="${PROJECT_SOURCE_DIR}/tools/consumers"
    TAUWALK_NODE_EXECUTABLE="${TAUWALK_NODE}"
    TAUWALK_BLENDER_EXECUTABLE="${TAUWALK_BLENDER}")

# Chromium, headless, driven by playwright-core (tools/consumers/browser_*.mjs): the report of the
# built-in street run and `tauwalk view` playing it. The run is made once, by the fixture; the
# screenshots are kept in test-artifacts/browser of the build folder. A test skips (exit 77),
# saying so, when Chromium or playwright-core is missing.
if(TAUWALK_NODE AND TARGET tauwalk_cli)
  set(browser_run_dir "${CMAKE_BINARY_DIR}/test-runs/browser-street")
  set(browser_artifacts "${CMAKE_BINARY_DIR}/test-artifacts/browser")
  add_test(NAME browser.street_run
           COMMAND tauwalk_cli run --quiet -o "${browser_run_dir}")
  set_tests_properties(browser.street_run PROPERTIES FIXTURES_SETUP browser_street)
  add_test(NAME browser.report
           COMMAND "${TAUWALK_NODE}" browser_report.mjs "${browser_run_dir}" "${browser_artifacts}"
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}/tools/consumers")
  add_test(NAME browser.viewer
           COMMAND "${TAUWALK_NODE}" browser_viewer.mjs $<TARGET_FILE:tauwalk_cli>
                   "${browser_run_dir}" "${browser_artifacts}"
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}/tools/consumers")
  set_tests_properties(browser.report browser.viewer PROPERTIES
                       FIXTURES_REQUIRED browser_street SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
