// affordance — to be written
