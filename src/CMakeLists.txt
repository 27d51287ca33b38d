# One library per module, in dependency order. Each module's sources are listed in its own folder.
foreach(module core scene world navigation body record perception affordance steering gait animation sim eval io report pipeline)
  add_subdirectory(${module})
endforeach()

# Everything, for applications that embed the whole pipeline.
add_library(tauwalk INTERFACE)
add_library(tauwalk::tauwalk ALIAS tauwalk)
target_link_libraries(tauwalk INTERFACE tauwalk::core tauwalk::scene tauwalk::world
                                        tauwalk::navigation tauwalk::body tauwalk::record tauwalk::animation
                                        tauwalk::perception tauwalk::affordance tauwalk::steering
                                        tauwalk::gait tauwalk::sim tauwalk::eval tauwalk::io tauwalk::report
                                        tauwalk::pipeline)
