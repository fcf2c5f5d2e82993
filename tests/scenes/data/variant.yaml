format: semloc-scene/1
name: variant
include: include/base.yaml
classes:
  payphone: {mesh: meshes/tiny.obj}
  clock: {scale: 2}
objects:
  - {class: payphone, xyz: [3, 3, 0]}
  - {class: clock, xyz: [4, 4, 3]}
robot: {camera_height: 1.2}
trajectory: {waypoints: [[5, 5], [6, 5]]}
lighting: {ambient: 0.6}
