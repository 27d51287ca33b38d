// metrics_json — to be written
