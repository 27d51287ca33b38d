tauwalk_test(animation_test
  SOURCES skeleton_test.cc forward_kinematics_test.cc
  DEPENDS tauwalk::animation)

# Full-body poses from real runs: feet on their footsteps, no skate, legs never hyperextended.
tauwalk_test(animation_pose_test
  SOURCES pose_synthesis_test.cc pose_sampler_test.cc
  DEPENDS tauwalk::tauwalk nlohmann_json::nlohmann_json)
# Its own program: it replaces the global operator new to count the allocations.
tauwalk_test(animation_alloc_test SOURCES pose_sampler_alloc_test.cc DEPENDS tauwalk::tauwalk
             tauwalk_counting_allocator)
