format: semloc-suite/1
# The robot carried off along its trajectory while the odometry reports an ordinary step.
name: kidnapping
cases:
  - name: station
    scene: ../scenes/station.yaml
    transforms:
      - kidnap: {step: [10, 20, 30], jump_frames: 0}
    run: {detectors: oracle, particles: 5000, steps: 60}
    seeds: {first: 1, count: 10}
    expect: {min_success_rate: 0.8}
  - name: symmetric_station
    scene: ../scenes/station.yaml
    transforms:
      - symmetrize: {centre: [44, 20.5], what: all}
      - kidnap: {step: 20}
    run: {detectors: oracle, particles: 5000, steps: 60}
    seeds: {first: 1, count: 10}
