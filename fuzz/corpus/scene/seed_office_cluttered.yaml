# The office with people, bins and chairs standing in front of its landmarks: seed 001's
# "objects partly occluded" condition. Same name and classes as office.yaml, so a database
# trained on the clean office fits it; evaluate with that database and the office's test path:
#   semloc features train scenes/office.yaml --out office.db
#   semloc features eval scenes/office_cluttered.yaml --db office.db \
#       --path scenes/office_test_path.csv --out DIR
# Every occluder stands at least 0.5 m from the test path's poses.
format: semloc-scene/1
include: office.yaml

distractors:
  # The west wall's bookshelves.
  - {mesh: assets/person.obj, xyz: [0.8, 4.2, 0], yaw_deg: 10}
  - {mesh: assets/trashcan.obj, xyz: [0.75, 5.8, 0]}
  # The south wall: bookshelf, PC table, printer.
  - {mesh: assets/chair.obj, xyz: [6.2, 0.75, 0], yaw_deg: 90}
  - {mesh: assets/trashcan.obj, xyz: [2.5, 0.8, 0]}
  - {mesh: assets/person.obj, xyz: [4.3, 0.8, 0], yaw_deg: 80}
  # The north PC table, the east wall's wash stand and printer.
  - {mesh: assets/trashcan.obj, xyz: [7.5, 9.2, 0]}
  - {mesh: assets/person.obj, xyz: [9.2, 5.2, 0], yaw_deg: 190}
  - {mesh: assets/trashcan.obj, xyz: [9.25, 7.8, 0]}
