// output_dir — to be written
