// locomotion_record — to be written
