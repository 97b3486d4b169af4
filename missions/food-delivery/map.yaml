# Places of the authors' Gazebo demo (world frame, metres), the route graph
# the carrier drove (home→A→B→kitchen, B→C→table, C→A→home), and the rooms
# and walls of the simulated hospital.
places:
  home:              { x: -0.2, y: -1.5 }
  waypoint_a:        { x: 4.0,  y: -1.0 }
  waypoint_b:        { x: 4.0,  y: -7.0 }
  kitchen:           { x: 0.5,  y: -7.0 }
  patient_room_door: { x: 4.0,  y: 3.0 }
  patient_table:     { x: 2.0,  y: 6.0 }
  bed_side:          { x: 0.6,  y: 3.4 }
  assistant_dock:    { x: 6.0,  y: 7.0 }

routes:
  - [home, waypoint_a]
  - [waypoint_a, waypoint_b]
  - [waypoint_b, kitchen]
  - [waypoint_a, patient_room_door]
  - [patient_room_door, patient_table]
  - [patient_room_door, bed_side]
  - [patient_table, bed_side]
  - [assistant_dock, patient_table]
  - [assistant_dock, patient_room_door]
