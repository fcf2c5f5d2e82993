format: semloc-scene/1
name: includes-old-format
include: old_format.yaml
