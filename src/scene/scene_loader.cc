// scene_loader — to be written
