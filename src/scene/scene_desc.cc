// scene_desc — to be written
