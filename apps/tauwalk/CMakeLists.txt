add_executable(tauwalk_cli main.cc)
set_target_properties(tauwalk_cli PROPERTIES OUTPUT_NAME tauwalk)
target_link_libraries(tauwalk_cli PRIVATE tauwalk::tauwalk CLI11::CLI11 fmt::fmt)
tauwalk_warnings(tauwalk_cli)
