format: semloc-suite/1
# The suite CI runs through CTest (tests/stress/CMakeLists.txt): a few short runs of each kind,
# under three minutes on two cores. docs/stress.md describes the format and the metrics.
name: ci
cases:
  # The shipped station with the oracle detector: it must localize, and no failure may be
  # blamed on the world (the symmetry break makes every place unique).
  - name: station
    scene: ../scenes/station.yaml
    run: {detectors: oracle, particles: 2000, steps: 30, first_frames: [0, 20]}
    seeds: [1, 2]
    expect: {min_success_rate: 0.75, max_median_converged_step: 20, max_world_ambiguous_rate: 0}
  # Landmarks gone from the world while the map keeps them. `semloc stress search` looks for
  # the fewest removed landmarks that make this case fail.
  - name: station_removed
    scene: ../scenes/station.yaml
    transforms:
      - remove_landmarks: {count: [0, 3, 24]}
    run: {detectors: oracle, particles: 2000, steps: 30}
    seeds: [1]
  # The layout made symmetric again: the oracle must find the half-turn alias, and the runs
  # that fail must fail because the world cannot tell the two poses apart.
  - name: symmetric_station
    scene: ../scenes/station.yaml
    transforms:
      - symmetrize: {centre: [44, 20.5], what: all}
    run: {detectors: oracle, particles: 2000, steps: 30}
    seeds: [1, 2]
    expect: {max_lost_rate: 0, max_wrong_choice_rate: 0}
  # Carried off at step 15: the filter must find itself again.
  - name: kidnapped
    scene: ../scenes/station.yaml
    transforms:
      - kidnap: {step: 15}
    run: {detectors: oracle, particles: 2000, steps: 40}
    seeds: [1]
    expect: {min_success_rate: 1}
