# nurse_dispenses by its trigger: the patient needs help and a nurse is in
# the room (so assisted_dispensing's trigger does not hold, nor, the patient
# not being self-sufficient, robot_dispenses'): the courier authenticates
# the nurse and unlocks its drawer; the nurse takes the medicine.
description: Inpatient who needs help, a nurse beside the bed.
seed: 32
people:
  - id: inpatient
    kind: inpatient
    state: needs-help
    posture: by-table
    position: { x: 9.2, y: 6.3 }
  - id: nurse
    kind: nurse
    position: { x: 7.1, y: 5.6 }
objects:
  prescription: { state: in-storage, holder: medicine_shelf }
expect: { dispense_medicine: nurse_dispenses }
