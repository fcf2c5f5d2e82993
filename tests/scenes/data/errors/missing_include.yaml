format: semloc-scene/1
name: missing-include
include: [../minimal.yaml, no_such_base.yaml]
