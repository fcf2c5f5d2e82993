format: semloc-scene/1
name: broken
floor: {min: [0, 0], max: [20, 10]}
ceiling_height: 4
structure:
  - {mesh: ../meshes/tiny.obj, box: [1, 1, 1], xyz: [1, 1, 0.5]}
  - {box: [1, 1, 1], xyz: [1, 1, 0.5], material: gold, up: y}
