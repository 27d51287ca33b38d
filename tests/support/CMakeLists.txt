# What several test folders need: files read and written whole, commands run through the shell.
add_library(tauwalk_test_support STATIC files.cc shell.cc)
target_include_directories(tauwalk_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
tauwalk_warnings(tauwalk_test_support)
# For the allocation tests alone, each a program of its own: it replaces operator new to count.
add_library(tauwalk_counting_allocator STATIC counting_allocator.cc)
target_include_directories(tauwalk_counting_allocator PUBLIC ${PROJECT_SOURCE_DIR}/tests)
tauwalk_warnings(tauwalk_counting_allocator)
