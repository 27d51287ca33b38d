// footstep_planner — to be written
