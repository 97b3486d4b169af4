# Patient floor (PC room 2), corridor and laboratory (metres).
places:
  transporter_dock: { x: 0.0,  y: 0.0 }
  pc_room_2:        { x: 5.0,  y: 4.0 }
  corridor:         { x: 5.0,  y: 0.0 }
  laboratory:       { x: 15.0, y: 0.0 }
  arm_station:      { x: 18.0, y: 2.0 }
  lab_storage:      { x: 18.0, y: -3.0 }

routes:
  - [transporter_dock, corridor]
  - [corridor, pc_room_2]
  - [corridor, laboratory]
  - [laboratory, arm_station]
  - [laboratory, lab_storage]

# The world's observable events; a human task's `done_when` names one.
events: [sample-deposited, sample-taken]
