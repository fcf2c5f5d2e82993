format: semloc-scene/0
name: old
floor: {min: [0, 0], max: [20, 10]}
ceiling_height: 4
