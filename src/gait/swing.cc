// swing — to be written
