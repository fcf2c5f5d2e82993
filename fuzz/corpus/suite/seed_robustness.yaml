format: semloc-suite/1
# Perturbations a deployed robot meets: crowds hiding landmarks, lighting and exposure,
# odometry faults, and a faulty detector (the oracle's miss rate, hallucinations, confusion).
name: robustness
cases:
  - name: crowd
    scene: ../scenes/station.yaml
    transforms:
      - crowd: {count: [0, 10, 20, 40]}
    run: {detectors: [oracle, soft], particles: 5000, steps: 40}
    seeds: {first: 1, count: 5}
  - name: lighting
    scene: ../scenes/station.yaml
    transforms:
      - lighting: {variation: [0, 0.3, 0.6], exposure_ev: [-1, 0, 1]}
    run: {detectors: [soft, hard], particles: 5000, steps: 40}
    seeds: {first: 1, count: 3}
  - name: odometry
    scene: ../scenes/station.yaml
    transforms:
      - odometry: {slip: [0, 0.1, 0.3], bias_w_deg: [0, 2, 5], dropout: [0, 0.2]}
    run: {detectors: oracle, particles: 5000, steps: 40}
    seeds: {first: 1, count: 3}
  - name: detector_faults
    scene: ../scenes/station.yaml
    transforms:
      - detector_faults: {miss: [0.05, 0.3, 0.6], hallucinations: [0, 1, 3], confusion: [0, 0.2]}
    run: {detectors: oracle, particles: 5000, steps: 40}
    seeds: {first: 1, count: 3}
