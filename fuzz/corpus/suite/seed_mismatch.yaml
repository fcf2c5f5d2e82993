format: semloc-suite/1
# The world no longer matches the map: landmarks moved, removed or swapped, or new objects the
# map does not have. The robot localizes in the shipped station's map throughout.
name: mismatch
cases:
  - name: moved
    scene: ../scenes/station.yaml
    transforms:
      - move_landmarks: {count: {from: 0, to: 8, step: 1}, distance_m: 3}
    run: {detectors: oracle, particles: 5000, steps: 40}
    seeds: {first: 1, count: 10}
  - name: removed
    scene: ../scenes/station.yaml
    transforms:
      - remove_landmarks: {count: [0, 4, 8, 12, 16]}
    run: {detectors: oracle, particles: 5000, steps: 40}
    seeds: {first: 1, count: 10}
  - name: swapped
    scene: ../scenes/station.yaml
    transforms:
      - swap_landmarks: {count: [0, 2, 4, 6]}
    run: {detectors: oracle, particles: 5000, steps: 40}
    seeds: {first: 1, count: 10}
  - name: added
    scene: ../scenes/station.yaml
    transforms:
      - add_objects: {count: [0, 4, 8, 16]}
    run: {detectors: oracle, particles: 5000, steps: 40}
    seeds: {first: 1, count: 10}
