// trace_json — to be written
