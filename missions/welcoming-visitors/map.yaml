# Hospital entrance hall, a corridor and a ward (metres).
places:
  entrance:         { x: 0.0,  y: 0.0 }
  information_desk: { x: 3.0,  y: 2.0 }
  escort_dock:      { x: -4.0, y: 2.0 }
  main_corridor:    { x: 12.0, y: 0.0 }
  cardiology_ward:  { x: 12.0, y: 15.0 }

routes:
  - [entrance, information_desk]
  - [entrance, escort_dock]
  - [entrance, main_corridor]
  - [main_corridor, cardiology_ward]

# The world's observable events; a human task's `done_when` names one.
events: [leave-approved, person-received]
