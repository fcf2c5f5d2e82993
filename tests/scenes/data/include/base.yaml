# Included by ../variant.yaml; its paths resolve against this folder.
format: semloc-scene/1
name: base
floor: {min: [0, 0], max: [40, 20]}
ceiling_height: 8
classes:
  clock: {mesh: ../meshes/tiny.obj}
  trashcan: {mesh: ../meshes/tiny.obj, scale: 0.5}
objects:
  - {class: clock, xyz: [1, 1, 3]}
  - {class: trashcan, xyz: [2, 2, 0]}
distractors:
  - {mesh: ../meshes/tiny.obj, xyz: [5, 5, 0]}
structure:
  - {box: [1, 1, 8], xyz: [10, 10, 4]}
robot: {camera_height: 1.6, start: {xy: [4, 4], yaw_deg: 0}}
trajectory: {waypoints: [[1, 10], [39, 10], [39, 19]], speed: 2}
lighting: {sun_intensity: 0.5, ambient: 0.2}
