# The 10 m x 10 m laboratory of seed 001 (Sec. 5: bookshelf, PC table, air cleaner, wash stand,
# printer, with repeats), furnished with the small objects of seed 002 (mug, cup, monitor,
# clock, door handle, ski boot) on desks, walls, the door and the floor.
#
# Meshes come from the asset generator (scenes/generator, see scenes/assets/README.md): z up,
# metres, front +x; origins at the base centre, or at the mounting point for wall-mounted
# things (clock, whiteboard, door handle). Against the south wall things face +y (yaw 90),
# north wall -y (yaw 270), west wall +x (yaw 0), east wall -x (yaw 180). Desk-top objects
# stand on the desk tops at z = 0.74.
format: semloc-scene/1
name: office-lab
floor: {min: [0, 0], max: [10, 10]}
ceiling_height: 3

structure:
  - {mesh: assets/office_room.obj, xyz: [0, 0, 0]}
  # The door leaf in the west wall's door frame (y 1.05..1.95); its handle is a landmark below.
  - {mesh: assets/door.obj, xyz: [0, 1.5, 0]}

classes:
  bookshelf: {mesh: assets/bookshelf.obj}
  pc_table: {mesh: assets/pc_table.obj}
  air_cleaner: {mesh: assets/air_cleaner.obj}
  wash_stand: {mesh: assets/wash_stand.obj}
  printer: {mesh: assets/printer.obj}
  mug: {mesh: assets/mug.obj}
  cup: {mesh: assets/cup.obj}
  monitor: {mesh: assets/monitor.obj}
  clock: {mesh: assets/wall_clock.obj}
  door_handle: {mesh: assets/door_handle.obj}
  ski_boot: {mesh: assets/ski_boot.obj}

objects:
  # Two bookshelves side by side on the west wall and one on the south wall.
  - {class: bookshelf, xyz: [0.18, 4.5, 0], yaw_deg: 0}
  - {class: bookshelf, xyz: [0.18, 5.52, 0], yaw_deg: 0, variation: {texture_variant: 1}}
  - {class: bookshelf, xyz: [6.5, 0.18, 0], yaw_deg: 90, variation: {texture_variant: 2}}
  # PC tables against the south and north walls.
  - {class: pc_table, xyz: [2.0, 0.36, 0], yaw_deg: 90}
  - {class: pc_table, xyz: [8.0, 9.64, 0], yaw_deg: 270}
  # Air cleaners in two corners.
  - {class: air_cleaner, xyz: [9.84, 0.6, 0], yaw_deg: 180}
  - {class: air_cleaner, xyz: [0.16, 9.3, 0], yaw_deg: 0}
  # Wash stand on the east wall.
  - {class: wash_stand, xyz: [9.75, 5.0, 0], yaw_deg: 180}
  # Printers: one on the east wall by the north PC table, one on the south wall.
  - {class: printer, xyz: [9.74, 8.0, 0], yaw_deg: 180}
  - {class: printer, xyz: [4.0, 0.26, 0], yaw_deg: 90}
  # Two facing desk pairs in the middle (desk tops at 0.74 m): monitors back to back, mugs
  # and cups beside them.
  - {class: monitor, xyz: [4.4, 3.5, 0.74], yaw_deg: 180}
  - {class: monitor, xyz: [5.6, 3.5, 0.74], yaw_deg: 0}
  - {class: monitor, xyz: [4.4, 6.5, 0.74], yaw_deg: 180}
  - {class: monitor, xyz: [5.6, 6.5, 0.74], yaw_deg: 0}
  - {class: mug, xyz: [4.1, 3.95, 0.74], yaw_deg: 30}
  - {class: mug, xyz: [5.9, 3.0, 0.74], yaw_deg: 200, variation: {texture_variant: 1}}
  - {class: mug, xyz: [4.0, 6.9, 0.74], yaw_deg: 120, variation: {texture_variant: 2}}
  - {class: mug, xyz: [8.3, 9.5, 0.72], yaw_deg: 250}
  - {class: cup, xyz: [4.05, 3.05, 0.74], yaw_deg: 0}
  - {class: cup, xyz: [6.0, 7.0, 0.74], yaw_deg: 0}
  - {class: cup, xyz: [1.6, 0.3, 0.72], yaw_deg: 0}
  # Wall clock on the east wall, 2.2 m up.
  - {class: clock, xyz: [10.0, 3.0, 2.2], yaw_deg: 180}
  # The door handle on the door leaf's face, latch side.
  - {class: door_handle, xyz: [0.04, 1.85, 1.0], yaw_deg: 0}
  # A pair of ski boots by the south wall, another by the door.
  - {class: ski_boot, xyz: [7.3, 0.45, 0], yaw_deg: 80}
  - {class: ski_boot, xyz: [7.55, 0.45, 0], yaw_deg: 100}
  - {class: ski_boot, xyz: [0.35, 2.4, 0], yaw_deg: 0}

distractors:
  - {mesh: assets/desk.obj, xyz: [4.2, 3.5, 0]}
  - {mesh: assets/desk.obj, xyz: [5.8, 3.5, 0], yaw_deg: 180}
  - {mesh: assets/desk.obj, xyz: [4.2, 6.5, 0]}
  - {mesh: assets/desk.obj, xyz: [5.8, 6.5, 0], yaw_deg: 180}
  - {mesh: assets/chair.obj, xyz: [3.35, 3.5, 0], yaw_deg: 0}
  - {mesh: assets/chair.obj, xyz: [6.65, 3.4, 0], yaw_deg: 170}
  - {mesh: assets/chair.obj, xyz: [3.35, 6.6, 0], yaw_deg: 15}
  - {mesh: assets/chair.obj, xyz: [6.65, 6.5, 0], yaw_deg: 180}
  - {mesh: assets/chair.obj, xyz: [2.0, 1.1, 0], yaw_deg: 270}
  - {mesh: assets/chair.obj, xyz: [8.0, 8.9, 0], yaw_deg: 100}
  - {mesh: assets/whiteboard.obj, xyz: [8.5, 0, 0.9], yaw_deg: 90}
  # A look-alike that is not in the map: a spare cup on the wash stand counter.
  - {mesh: assets/cup.obj, xyz: [9.7, 5.22, 0.86], variation: {color_jitter: 0.3}}

robot: {camera_height: 1.2, start: {xy: [2, 2], yaw_deg: 0}}

# A loop around the desk islands, then through the aisle between them; 27.5 m, 56 frames.
trajectory:
  waypoints: [[2, 2], [8, 2], [8, 8], [2, 8], [2, 5], [8.5, 5]]
  speed: 0.5
  frame_spacing: 0.5

sensors:
  panorama: {width: 2048, height: 512, model: cylindrical, min_elevation_deg: -40,
             max_elevation_deg: 50}
  # A planar scanner, and the pan/tilt line scanner of seed 002 (its defaults: 0.5 deg,
  # 75 lines/s, 37.5 deg/s) that the multi-modal detector reads.
  laser_2d: {fov_deg: 270, resolution_deg: 0.25, mount_height: 0.3, max_range: 20,
             noise: {range_sigma: 0.01, dropout_probability: 0.005}}
  tilting_laser: {noise: {range_sigma: 0.005}}
  # Seed 002's camera next to that scanner (defaults: 640 x 480, 60 deg across, 1.25 m up,
  # 10 deg down); `semloc sr-eval` fuses the two.
  camera: {width: 640, height: 480, hfov_deg: 60, mount: {xyz: [0, 0, 1.25], pitch_deg: -10}}

lighting: {sun_direction: [0.2, -0.4, -1.0], sun_intensity: 0.4, ambient: 0.6}

# Mild camera degradations (scenes/README.md): indoors the exposure is longer and the image a
# little noisier and softer than in the station.
degradations: {exposure_time_s: 0.015, gaussian_sigma: 2.5, shot_noise_scale: 0.3,
               downsample_factor: 1.25, lighting_variation: 0.08, lighting_cycles: 3}
