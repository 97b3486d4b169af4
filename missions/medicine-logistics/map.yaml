# Pharmacy, corridor, one patient room and the robots' docks (metres).
places:
  courier_dock:   { x: 0.0,  y: 0.0 }
  pharmacy:       { x: 0.0,  y: -5.0 }
  corridor:       { x: 8.0,  y: 0.0 }
  patient_room:   { x: 8.0,  y: 6.0 }
  assistant_dock: { x: 14.0, y: 0.0 }

routes:
  - [courier_dock, pharmacy]
  - [courier_dock, corridor]
  - [corridor, patient_room]
  - [corridor, assistant_dock]

# The world's observable events; a human task's `done_when` names one.
events: [medicine-taken]
