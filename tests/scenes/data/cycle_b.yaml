format: semloc-scene/1
name: cycle-b
include: [cycle_a.yaml]
