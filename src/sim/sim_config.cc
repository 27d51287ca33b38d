// sim_config — to be written
