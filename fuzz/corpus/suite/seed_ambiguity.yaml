format: semloc-suite/1
# Genuine ambiguity: the station made symmetric again, a lattice of identical landmarks, and
# look-alike distractors. docs/stress.md has the measured numbers.
name: ambiguity
cases:
  # The landmarks and distractors mirrored by the hall's half turn: only the booth's doorway
  # tells the halves apart.
  - name: symmetric_station
    scene: ../scenes/station.yaml
    transforms:
      - symmetrize: {centre: [44, 20.5], what: all}
    run: {detectors: oracle, particles: 10000, steps: 60}
    seeds: {first: 1, count: 20}
    # 0.95 is the goal; the loop's filter reaches 0.67, 0.84 with `initial_reset: 0.5,
    # initial_modes: likelihood` (docs/stress.md), so this suite exits 1 until the filter
    # finds both twins sooner.
    expect: {min_mode_coverage: 0.95, max_lost_rate: 0, max_wrong_choice_rate: 0}
  # Seed 000's claim under real ambiguity: the soft detector against the hard one.
  - name: symmetric_station_images
    scene: ../scenes/station.yaml
    transforms:
      - symmetrize: {centre: [44, 20.5], what: all}
    run: {detectors: [soft, hard], particles: 10000, steps: 60}
    seeds: {first: 1, count: 20}
  # The shipped station for comparison: unambiguous, so no failure may blame the world.
  - name: shipped_station
    scene: ../scenes/station.yaml
    run: {detectors: oracle, particles: 10000, steps: 60}
    seeds: {first: 1, count: 20}
    expect: {min_success_rate: 0.9, max_world_ambiguous_rate: 0}
  # Six identical trashcans on a 3 x 2 grid off the path, the distractors mirrored too: a half
  # turn maps the whole layout onto itself.
  - name: lattice
    scene: ../scenes/station.yaml
    transforms:
      - symmetrize: {centre: [44, 20.5], what: all}
      - lattice: {class: trashcan, rows: 2, cols: 3, spacing_m: [22, 28], centre: [44, 20.5]}
    run: {detectors: oracle, particles: 10000, steps: 60}
    seeds: {first: 1, count: 10}
  # Trashcan look-alikes near the path: the image detectors see them, the map does not.
  - name: look_alikes
    scene: ../scenes/station.yaml
    transforms:
      - look_alikes: {class: trashcan, count: [0, 4, 8, 16]}
    run: {detectors: [soft, hard], particles: 5000, steps: 40}
    seeds: {first: 1, count: 5}
