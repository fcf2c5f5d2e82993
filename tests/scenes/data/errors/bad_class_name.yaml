format: semloc-scene/1
name: broken
floor: {min: [0, 0], max: [20, 10]}
ceiling_height: 4
classes:
  Ticket-Machine: {mesh: ../meshes/tiny.obj}
