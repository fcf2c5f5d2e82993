format: semloc-scene/1
name: many
floor: {min: [0, 0], max: [20, 10]}
ceiling_height: -3
classes:
  clock: {mesh: ../meshes/tiny.obj, up: sideways}
objects:
  - {class: clock, xyz: [1, 2], colour: red}
  - {class: mug, xyz: [1, 2, 3]}
trajectory: {waypoints: [[1, 1]], speed: 0}
sensors:
  panorama: {width: 0, model: fisheye}
  laser: {}
