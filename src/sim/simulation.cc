// simulation — to be written
