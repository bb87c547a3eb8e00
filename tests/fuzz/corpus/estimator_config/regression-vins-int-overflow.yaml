%YAML:1.0
min_dist: 1e300
