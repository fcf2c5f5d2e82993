format: semloc-scene/1
name: cycle-a
include: cycle_b.yaml
