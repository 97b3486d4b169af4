# assisted_dispensing: the patient needs help and no nurse is in the room:
# the courier calls the dispensing assistant robot, unlocks its drawer for
# it; the assistant takes the medicine, puts the pills on the bedside table
# (where the patient takes them) and goes back to its dock.
description: Inpatient who needs help, alone in the room.
seed: 33
people:
  - id: inpatient
    kind: inpatient
    state: needs-help
    posture: by-table
    position: { x: 9.2, y: 6.3 }
objects:
  prescription: { state: in-storage, holder: medicine_shelf }
expect: { dispense_medicine: assisted_dispensing }
