format: semloc-scene/1
name: minimal
floor: {min: [0, 0], max: [20, 10]}
ceiling_height: 4
classes:
  clock: {mesh: meshes/tiny.obj}
  trashcan: {mesh: meshes/tiny.obj, scale: 0.5, up: y}
objects:
  - {class: clock, xyz: [2, 9.9, 2.5], yaw_deg: 270}
  - {class: trashcan, xyz: [5, 1, 0], scale: 2}
robot: {camera_height: 1.5, start: {xy: [3, 4], yaw_deg: 90}}
