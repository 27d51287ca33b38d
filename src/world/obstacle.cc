// obstacle — to be written
