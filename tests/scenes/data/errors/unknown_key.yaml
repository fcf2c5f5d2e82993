format: semloc-scene/1
name: broken
floor: {min: [0, 0], max: [20, 10]}
objetcs: []
ceiling_height: 4
robot: {camera_height: 1.5, strat: {xy: [1, 1]}}
