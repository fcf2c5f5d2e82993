format: semloc-scene/1
name: broken
floor: {min: [0, 0], max: [20, 10]}
ceiling_height: 4
classes:
  clock: {mesh: ../meshes/tiny.obj}
objects:
  - {class: clock, xyz: [1, 2, 0.5]}
  - {class: clock, xyz: [1, 2, 0.5]}
  - {class: clock, xyz: [1, 2, 0.5]}
  - {class: clock, xyz: [.nan, 2, 0.5]}
