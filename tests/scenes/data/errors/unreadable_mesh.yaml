format: semloc-scene/1
name: broken
floor: {min: [0, 0], max: [20, 10]}
ceiling_height: 4
distractors:
  - {mesh: ../meshes/not_a_file.obj, xyz: [1, 1, 0]}
