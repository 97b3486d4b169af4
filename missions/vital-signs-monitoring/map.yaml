# A ward corridor: nurse station, one patient room (door and bed side), the
# sterilization bay and the charging dock (metres).
places:
  nurse_station:     { x: 0.0,  y: 0.0 }
  charging_dock:     { x: -3.0, y: 0.0 }
  corridor:          { x: 6.0,  y: 0.0 }
  room_door:         { x: 6.0,  y: 3.0 }
  bed_side:          { x: 8.0,  y: 5.0 }
  sterilization_bay: { x: 12.0, y: 0.0 }

routes:
  - [nurse_station, charging_dock]
  - [nurse_station, corridor]
  - [corridor, room_door]
  - [room_door, bed_side]
  - [corridor, sterilization_bay]

# The world's observable events; a human task's `done_when` names one.
events: [patient-ready]
