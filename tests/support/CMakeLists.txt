# What several test folders need: files read and written whole, commands run through the shell,
# and where the files from outside the tree are (SteerSuite's cases, the reference checkers).
add_library(tauwalk_test_support STATIC files.cc shell.cc external_data.cc)
target_include_directories(tauwalk_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(tauwalk_test_support PRIVATE
    TAUWALK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TAUWALK_SHARED_DIR="${TAUWALK_SHARED_DIR}"
    TAUWALK_STEERSUITE_DIR="${TAUWALK_STEERSUITE_DIR}")
tauwalk_warnings(tauwalk_test_support)
# For the allocation tests alone, each a program of its own: it replaces operator new to count.
add_library(tauwalk_counting_allocator STATIC counting_allocator.cc)
target_include_directories(tauwalk_counting_allocator PUBLIC ${PROJECT_SOURCE_DIR}/tests)
tauwalk_warnings(tauwalk_counting_allocator)
