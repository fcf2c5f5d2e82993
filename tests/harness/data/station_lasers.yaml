# The shipped station with one laser of each kind, so datasets of it carry scan/, scan_3d/ and
# scan_tilting/ with noise (tests/harness/dataset_test.cpp). Kept small for CI.
format: semloc-scene/1
include: ../../../scenes/station.yaml
name: station-main-hall-lasers
sensors:
  laser_2d: {noise: {range_sigma: 0.01, dropout_probability: 0.02}}
  laser_3d: {beams: 16, columns: 512, noise: {range_sigma: 0.02, angular_jitter_deg: 0.05}}
  tilting_laser: {resolution_deg: 1.0, pan_min_deg: -10, pan_max_deg: 10}
