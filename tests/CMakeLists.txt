# Tests mirror the modules; each folder lists its own test sources.
add_subdirectory(support)
foreach(dir core scene world navigation body record perception affordance steering gait sim animation eval io report pipeline scenarios cli consumers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The layers of DESIGN.md, as src/CMakeLists.txt orders the modules and each declares what it uses:
# fails, naming file and line, on an include of a module that is not declared (tools/check_layers.py).
find_program(TAUWALK_PYTHON3 python3 HINTS /usr/bin)
if(TAUWALK_PYTHON3)
  add_test(NAME layers COMMAND "${TAUWALK_PYTHON3}" "${PROJECT_SOURCE_DIR}/tools/check_layers.py"
                               "${PROJECT_SOURCE_DIR}")
endif()

# scripts/get_steersuite_cases.sh --from, on a copy of the cases (skipped without them).
add_test(NAME scripts.get_steersuite_cases
         COMMAND bash "${PROJECT_SOURCE_DIR}/tests/scripts/get_steersuite_cases_test.sh"
                 "${PROJECT_SOURCE_DIR}" "${TAUWALK_STEERSUITE_DIR}")
set_tests_properties(scripts.get_steersuite_cases PROPERTIES SKIP_RETURN_CODE 77)
