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
