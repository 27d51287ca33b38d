// metrics — to be written
