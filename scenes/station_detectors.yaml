format: semloc-detector-settings/1
# Detector settings of the shipped station, read by `semloc detect-eval` and `semloc run` over
# semloc's defaults (docs/formats.md lists every key).
#
# Seed 000 Fig. 8 thresholds the soft heatmaps with a value "chosen appropriately for each object
# category": these are the F1-optimal ones on the station's held-out odd trajectory frames,
#   semloc detect-eval scenes/station.yaml --first-frame 1 --stride 2 --select-thresholds
# (the CI test and the docs' table are of the even frames).
hard:
  thresholds: {clock: 0.64, trashcan: 0.76, payphone: 0.51, ticket_machine: 0.55}
