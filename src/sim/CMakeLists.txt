tauwalk_module(sim
  SOURCES crowd.cc crowd_grid.cc step_pool.cc sim_config.cc simulation.cc walker.cc walker_step.cc
  DEPENDS tauwalk::core tauwalk::scene tauwalk::world tauwalk::body tauwalk::perception
          tauwalk::affordance tauwalk::steering tauwalk::gait tauwalk::navigation tauwalk::record
          Threads::Threads)
