format: semloc-scene/1
classes: {}
