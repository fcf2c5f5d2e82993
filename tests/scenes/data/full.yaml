# Every key of semloc-scene/1, for the SceneToYaml round trip.
format: semloc-scene/1
name: full-scene
floor: {min: [-5, -2.5], max: [30, 12]}
ceiling_height: 6.5
variation: {color_jitter: 0.1, texture_variant: 1, seed: 42}
structure:
  - {mesh: meshes/tiny.obj, xyz: [0, 0, 0], yaw_deg: 10, scale: 3, up: y, variation: {seed: 7}}
  - {box: [1.5, 1.5, 6.5], xyz: [20, 10, 3.25], material: stone}
  - {box: [0.2, 4, 2], xyz: [1, 1, 1], yaw_deg: -30}
classes:
  clock: {mesh: meshes/tiny.obj, scale: 0.4}
  ticket_machine: {mesh: meshes/tiny.obj, up: y}
objects:
  - {class: clock, xyz: [10.1, 11.9, 3.0], yaw_deg: 270}
  - {class: ticket_machine, xyz: [3, 2, 0], yaw_deg: 180, scale: 1.25, variation: {color_jitter: 0.5}}
  - {class: clock, xyz: [25, 0.3, 2.75], yaw_deg: 0.1}
distractors:
  - {mesh: meshes/tiny.obj, xyz: [7, 7, 0], yaw_deg: 45, scale: 0.8, up: y}
robot: {camera_height: 1.6, start: {xy: [10, 5], yaw_deg: -90}}
trajectory: {waypoints: [[1, 1], [21, 1], [21, 11]], speed: 0.7, frame_spacing: 1.5}
sensors:
  panorama: {width: 1024, height: 256, model: equirectangular, min_elevation_deg: -30, max_elevation_deg: 60}
lighting: {sun_direction: [0.1, -0.2, -1], sun_intensity: 0.9, ambient: 0.3}
