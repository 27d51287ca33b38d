// world — to be written
