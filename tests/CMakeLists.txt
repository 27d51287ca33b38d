# Tests mirror the modules; each folder lists its own test sources.
add_subdirectory(support)
foreach(dir core scene world navigation body record perception affordance steering gait sim animation eval io report pipeline scenarios cli consumers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
