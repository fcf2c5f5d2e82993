format: semloc-scene/1
name: broken
floor: {min: [0, 0], max: [20, 10]}
ceiling_height: 4
structure:
  - {box: [1, -2, 3], xyz: [5, 5, 1.5]}
