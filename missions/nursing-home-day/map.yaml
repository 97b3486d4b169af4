# The nursing home's ground floor (metres).
places:
  robot_dock:   { x: 0.0,  y: 0.0 }
  hallway:      { x: 5.0,  y: 0.0 }
  common_room:  { x: 10.0, y: 3.0 }
  dining_room:  { x: 10.0, y: -4.0 }

routes:
  - [robot_dock, hallway]
  - [hallway, common_room]
  - [hallway, dining_room]
  - [common_room, dining_room]

# The world's observable events; a human task's `done_when` names one.
events: [log-reviewed, medication-given]
