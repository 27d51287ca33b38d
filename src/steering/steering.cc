// steering — to be written
