// body — to be written
