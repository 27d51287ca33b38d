tauwalk_test(core_test
  SOURCES result_test.cc vec_test.cc fixed_text_test.cc number_text_test.cc range_check_test.cc
  DEPENDS tauwalk::core)

# Every public header compiles on its own: one translation unit per header, built into a library
# that is part of the test build.
file(GLOB_RECURSE public_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/tauwalk/*.h)
set(header_units)
foreach(header ${public_headers})
  file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR}/include ${header})
  string(REPLACE "/" "_" unit_name ${relative})
  set(unit ${CMAKE_CURRENT_BINARY_DIR}/header_check/${unit_name}.cc)
  file(CONFIGURE OUTPUT ${unit} CONTENT "#include \"${relative}\"\n")
  list(APPEND header_units ${unit})
endforeach()
add_library(tauwalk_header_check OBJECT ${header_units})
target_link_libraries(tauwalk_header_check PRIVATE tauwalk::tauwalk)
tauwalk_warnings(tauwalk_header_check)
