// builtin_scenes — to be written
