// perception — to be written
