format: semloc-scene/1
name: broken
floor: {min: [0, 10], max: [20, 5]}
ceiling_height: 4
