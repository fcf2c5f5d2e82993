# The main hall of a large urban rail station (seed 000, Sec. V: 88 m x 41 m, 29 m high), with
# the four landmark classes of that paper: clock, trashcan, payphone, ticket_machine.
#
# The layout is deliberately ambiguous, as real stations are, but it has no exact global twin.
# The hall itself (pilasters, arches, booth, benches) has 180-degree rotational symmetry about
# the hall centre (44, 20.5), and most landmarks nearly follow it: clock + trashcan pairs repeat
# along both long walls, a ticket-machine group stands in a blind arch on each long wall, and
# payphones and trashcans stand by both end walls. Six placements break the symmetry, so that a
# stretch of the path can look like a stretch on the other side of the hall but the whole
# layout never maps onto itself: the north wall's third clock hangs on the pilaster at x = 77
# (the south wall's at x = 66), the south ticket-machine group has two machines (the north
# one three), the north long-wall payphone stands at x = 46.3 (the south one at x = 35.5, whose
# twin spot is x = 52.5), and three trashcans stand off their twin spots (under the x = 77
# clock, east of the south machines, by the east end wall at y = 36.5). Pilaster bases hide
# wall-hugging things from grazing views, as in a real hall. The hidden trashcan and the
# distractors (kiosk signs, the departure board, people) break the symmetry too.
#
# Hidden landmark: the trashcan at (42.0, 21.6) stands in the back corner of the closed
# information booth in the middle of the hall (6 m x 4 m, 3.2 m high, its only doorway in the
# east wall at y 18.9..20.1). From the start pose (8, 12) and every frame west of the booth its
# visible fraction is 0; it shows only through the doorway, from the leg that runs south past
# the booth at x = 49.3 (fully at the frame near (49.3, 18.7)).
#
# Meshes come from the asset generator (scenes/generator, see scenes/assets/README.md): z up,
# metres, front +x. Wall-mounted meshes (clock, poster, departure board) have their origin at
# the mounting point; everything else at its base centre. South-wall things face +y
# (yaw 90), north-wall things face -y (yaw 270).
format: semloc-scene/1
name: station-main-hall
floor: {min: [0, 0], max: [88, 41]}
ceiling_height: 29

structure:
  - {mesh: assets/hall.obj, xyz: [0, 0, 0]}
  # Pilasters every 11 m on both long walls; they carry the clocks and posters.
  - {mesh: assets/pillar.obj, xyz: [11, 0, 0], yaw_deg: 90}
  - {mesh: assets/pillar.obj, xyz: [22, 0, 0], yaw_deg: 90}
  - {mesh: assets/pillar.obj, xyz: [33, 0, 0], yaw_deg: 90}
  - {mesh: assets/pillar.obj, xyz: [44, 0, 0], yaw_deg: 90}
  - {mesh: assets/pillar.obj, xyz: [55, 0, 0], yaw_deg: 90}
  - {mesh: assets/pillar.obj, xyz: [66, 0, 0], yaw_deg: 90}
  - {mesh: assets/pillar.obj, xyz: [77, 0, 0], yaw_deg: 90}
  - {mesh: assets/pillar.obj, xyz: [11, 41, 0], yaw_deg: 270}
  - {mesh: assets/pillar.obj, xyz: [22, 41, 0], yaw_deg: 270}
  - {mesh: assets/pillar.obj, xyz: [33, 41, 0], yaw_deg: 270}
  - {mesh: assets/pillar.obj, xyz: [44, 41, 0], yaw_deg: 270}
  - {mesh: assets/pillar.obj, xyz: [55, 41, 0], yaw_deg: 270}
  - {mesh: assets/pillar.obj, xyz: [66, 41, 0], yaw_deg: 270}
  - {mesh: assets/pillar.obj, xyz: [77, 41, 0], yaw_deg: 270}
  # Information booth in the centre (hides one trashcan, see the header).
  - {mesh: assets/info_booth.obj, xyz: [44, 20.5, 0]}

classes:
  clock: {mesh: assets/clock.obj}
  trashcan: {mesh: assets/trashcan.obj}
  payphone: {mesh: assets/payphone.obj}
  ticket_machine: {mesh: assets/ticket_machine.obj}

objects:
  # Bracket clocks on the pilasters at x = 22, 44, 66, 5.5 m up, dials facing along the hall.
  - {class: clock, xyz: [22, 1.06, 5.5], yaw_deg: 90}
  - {class: clock, xyz: [44, 1.06, 5.5], yaw_deg: 90}
  - {class: clock, xyz: [66, 1.06, 5.5], yaw_deg: 90}
  - {class: clock, xyz: [22, 39.94, 5.5], yaw_deg: 270}
  - {class: clock, xyz: [44, 39.94, 5.5], yaw_deg: 270}
  - {class: clock, xyz: [77, 39.94, 5.5], yaw_deg: 270}
  # A trashcan in front of every clock pilaster, under its clock: the repeated clock +
  # trashcan pair along both long walls (the north wall's third pair at x = 77, not 66).
  - {class: trashcan, xyz: [22, 1.65, 0], yaw_deg: 90}
  - {class: trashcan, xyz: [44, 1.65, 0], yaw_deg: 90, variation: {texture_variant: 1}}
  - {class: trashcan, xyz: [66, 1.65, 0], yaw_deg: 90}
  - {class: trashcan, xyz: [22, 39.35, 0], yaw_deg: 270}
  - {class: trashcan, xyz: [44, 39.35, 0], yaw_deg: 270, variation: {texture_variant: 1}}
  - {class: trashcan, xyz: [77, 39.35, 0], yaw_deg: 270}
  # Beside the ticket-machine groups and by the end-wall doors.
  - {class: trashcan, xyz: [30.0, 40.55, 0], yaw_deg: 270, variation: {texture_variant: 2}}
  - {class: trashcan, xyz: [63.3, 0.45, 0], yaw_deg: 90, variation: {texture_variant: 2}}
  - {class: trashcan, xyz: [0.45, 8.0, 0], yaw_deg: 0, variation: {texture_variant: 3}}
  - {class: trashcan, xyz: [87.55, 36.5, 0], yaw_deg: 180, variation: {texture_variant: 3}}
  # Hidden inside the information booth.
  - {class: trashcan, xyz: [42.0, 21.6, 0], yaw_deg: 0}
  # Payphones: one on each long wall, west of a doorway bay (not twins: the north one is 6.2 m
  # west of the south one's twin spot), and a pair on the end walls.
  - {class: payphone, xyz: [35.5, 0.3, 0], yaw_deg: 90}
  - {class: payphone, xyz: [46.3, 40.7, 0], yaw_deg: 270}
  - {class: payphone, xyz: [87.7, 5.5, 0], yaw_deg: 180}
  - {class: payphone, xyz: [0.3, 35.5, 0], yaw_deg: 0}
  # Two groups of ticket machines in the blind arches of the bays 22..33 (north, three) and
  # 55..66 (south, two).
  - {class: ticket_machine, xyz: [26.6, 40.7, 0], yaw_deg: 270}
  - {class: ticket_machine, xyz: [27.5, 40.7, 0], yaw_deg: 270}
  - {class: ticket_machine, xyz: [28.4, 40.7, 0], yaw_deg: 270}
  - {class: ticket_machine, xyz: [60.05, 0.3, 0], yaw_deg: 90}
  - {class: ticket_machine, xyz: [60.95, 0.3, 0], yaw_deg: 90}

distractors:
  # Two blocks of long double-sided benches, five rows of three, either side of the booth.
  - {mesh: assets/bench.obj, xyz: [24, 16.5, 0]}
  - {mesh: assets/bench.obj, xyz: [24, 20.5, 0]}
  - {mesh: assets/bench.obj, xyz: [24, 24.5, 0]}
  - {mesh: assets/bench.obj, xyz: [27, 16.5, 0]}
  - {mesh: assets/bench.obj, xyz: [27, 20.5, 0]}
  - {mesh: assets/bench.obj, xyz: [27, 24.5, 0]}
  - {mesh: assets/bench.obj, xyz: [30, 16.5, 0]}
  - {mesh: assets/bench.obj, xyz: [30, 20.5, 0]}
  - {mesh: assets/bench.obj, xyz: [30, 24.5, 0]}
  - {mesh: assets/bench.obj, xyz: [33, 16.5, 0]}
  - {mesh: assets/bench.obj, xyz: [33, 20.5, 0]}
  - {mesh: assets/bench.obj, xyz: [33, 24.5, 0]}
  - {mesh: assets/bench.obj, xyz: [36, 16.5, 0]}
  - {mesh: assets/bench.obj, xyz: [36, 20.5, 0]}
  - {mesh: assets/bench.obj, xyz: [36, 24.5, 0]}
  - {mesh: assets/bench.obj, xyz: [52, 16.5, 0]}
  - {mesh: assets/bench.obj, xyz: [52, 20.5, 0]}
  - {mesh: assets/bench.obj, xyz: [52, 24.5, 0]}
  - {mesh: assets/bench.obj, xyz: [55, 16.5, 0]}
  - {mesh: assets/bench.obj, xyz: [55, 20.5, 0]}
  - {mesh: assets/bench.obj, xyz: [55, 24.5, 0]}
  - {mesh: assets/bench.obj, xyz: [58, 16.5, 0]}
  - {mesh: assets/bench.obj, xyz: [58, 20.5, 0]}
  - {mesh: assets/bench.obj, xyz: [58, 24.5, 0]}
  - {mesh: assets/bench.obj, xyz: [61, 16.5, 0]}
  - {mesh: assets/bench.obj, xyz: [61, 20.5, 0]}
  - {mesh: assets/bench.obj, xyz: [61, 24.5, 0]}
  - {mesh: assets/bench.obj, xyz: [64, 16.5, 0]}
  - {mesh: assets/bench.obj, xyz: [64, 20.5, 0]}
  - {mesh: assets/bench.obj, xyz: [64, 24.5, 0]}
  # Kiosks at both ends of the bench area: a newsstand and a cafe.
  - {mesh: assets/kiosk.obj, xyz: [16, 20.5, 0]}
  - {mesh: assets/kiosk.obj, xyz: [72, 20.5, 0], yaw_deg: 180, variation: {texture_variant: 1}}
  # Four chandeliers on the hall's long axis, hung from the middle ceiling beam (28 m).
  - {mesh: assets/chandelier.obj, xyz: [16.5, 20.5, 28]}
  - {mesh: assets/chandelier.obj, xyz: [38.5, 20.5, 28]}
  - {mesh: assets/chandelier.obj, xyz: [49.5, 20.5, 28]}
  - {mesh: assets/chandelier.obj, xyz: [71.5, 20.5, 28]}
  # Departure board over the middle east doorway.
  - {mesh: assets/departure_board.obj, xyz: [88, 20.5, 7.8], yaw_deg: 180}
  # Posters on the pilasters without clocks, and on the booth.
  - {mesh: assets/poster.obj, xyz: [11, 1.06, 1.6], yaw_deg: 90}
  - {mesh: assets/poster.obj, xyz: [33, 1.06, 1.6], yaw_deg: 90, variation: {texture_variant: 1}}
  - {mesh: assets/poster.obj, xyz: [55, 1.06, 1.6], yaw_deg: 90, variation: {texture_variant: 2}}
  - {mesh: assets/poster.obj, xyz: [77, 1.06, 1.6], yaw_deg: 90, variation: {texture_variant: 3}}
  - {mesh: assets/poster.obj, xyz: [11, 39.94, 1.6], yaw_deg: 270, variation: {texture_variant: 4}}
  - {mesh: assets/poster.obj, xyz: [33, 39.94, 1.6], yaw_deg: 270, variation: {texture_variant: 2}}
  - {mesh: assets/poster.obj, xyz: [55, 39.94, 1.6], yaw_deg: 270, variation: {texture_variant: 1}}
  - {mesh: assets/poster.obj, xyz: [66, 39.94, 1.6], yaw_deg: 270}
  - {mesh: assets/poster.obj, xyz: [41.0, 20.5, 0.6], yaw_deg: 180, variation: {texture_variant: 3}}
  - {mesh: assets/poster.obj, xyz: [44, 18.5, 0.6], yaw_deg: 270, variation: {texture_variant: 4}}
  - {mesh: assets/poster.obj, xyz: [44, 22.5, 0.6], yaw_deg: 90}
  # Standing people (clothing variants 0..5), all at least 1.5 m off the robot's path.
  - {mesh: assets/person.obj, xyz: [25.5, 14.2, 0], yaw_deg: 200}
  - {mesh: assets/person.obj, xyz: [34.0, 27.0, 0], yaw_deg: 90, variation: {texture_variant: 1}}
  - {mesh: assets/person.obj, xyz: [40.0, 25.0, 0], yaw_deg: 300, variation: {texture_variant: 2}}
  - {mesh: assets/person.obj, xyz: [53.5, 14.0, 0], yaw_deg: 20, variation: {texture_variant: 3}}
  - {mesh: assets/person.obj, xyz: [62.0, 27.3, 0], yaw_deg: 160, variation: {texture_variant: 4}}
  - {mesh: assets/person.obj, xyz: [70.0, 8.0, 0], yaw_deg: 250, variation: {texture_variant: 5}}
  - {mesh: assets/person.obj, xyz: [18.0, 9.5, 0], yaw_deg: 45, variation: {texture_variant: 1}}
  - {mesh: assets/person.obj, xyz: [12.0, 33.0, 0], yaw_deg: 330, variation: {texture_variant: 2}}
  - {mesh: assets/person.obj, xyz: [30.0, 36.5, 0], yaw_deg: 120}
  - {mesh: assets/person.obj, xyz: [27.5, 39.5, 0], yaw_deg: 90, variation: {texture_variant: 3}}
  - {mesh: assets/person.obj, xyz: [60.5, 1.5, 0], yaw_deg: 270, variation: {texture_variant: 4}}
  - {mesh: assets/person.obj, xyz: [35.5, 1.5, 0], yaw_deg: 270, variation: {texture_variant: 5}}
  - {mesh: assets/person.obj, xyz: [75.0, 35.0, 0], yaw_deg: 200, variation: {texture_variant: 1}}
  - {mesh: assets/person.obj, xyz: [45.0, 33.5, 0], yaw_deg: 10, variation: {texture_variant: 2}}
  - {mesh: assets/person.obj, xyz: [84.0, 22.0, 0], yaw_deg: 180}

robot: {camera_height: 1.6, start: {xy: [8, 12], yaw_deg: 0}}

# East along the south lane, north at the east end, west along the north lane, south past the
# booth's doorway, then west along the south lane again: the south lane is seen in both
# directions, and the north lane looks much like the south lane turned round (the near-symmetry
# above).
# 178 m, 89 frames.
trajectory:
  waypoints: [[8, 12], [80, 12], [80, 29], [49.3, 29], [49.3, 12], [8, 12]]
  speed: 1.0
  frame_spacing: 2.0

sensors:
  panorama: {width: 2048, height: 512, model: cylindrical, min_elevation_deg: -30,
             max_elevation_deg: 60}
  # A SICK-style planar scanner at knee height, with the noise of a real one.
  laser_2d: {fov_deg: 270, resolution_deg: 0.25, mount_height: 0.3, max_range: 30,
             noise: {range_sigma: 0.01, dropout_probability: 0.005}}

lighting: {sun_direction: [0.3, 0.2, -1.0], sun_intensity: 0.5, ambient: 0.55}

# Mild camera degradations (scenes/README.md): a 10 ms exposure blurs the sides by about 1.6 px
# at walking speed 2 m away, a little sensor noise, slow light fall-off across the hall.
degradations: {exposure_time_s: 0.01, gaussian_sigma: 2, shot_noise_scale: 0.2,
               lighting_variation: 0.06, lighting_cycles: 2}

# Tuned detector settings (per-class hard thresholds), read by detect-eval and semloc run.
detector_settings: station_detectors.yaml
