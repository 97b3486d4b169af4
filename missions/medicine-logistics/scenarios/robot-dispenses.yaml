# robot_dispenses: the patient's record says self-sufficient. A nurse is in
# the room too (nurse_dispenses' trigger holds as well), but the courier's
# own dispensing has the higher priority: it recognizes the patient, asks
# its questions, puts the pills on the bedside table and watches the
# patient take them.
description: Self-sufficient inpatient by the bedside table, a nurse in the room.
seed: 31
people:
  - id: inpatient
    kind: inpatient
    state: self-sufficient
    posture: by-table
    position: { x: 9.2, y: 6.3 }     # 0.9 m from the bedside table
  - id: nurse
    kind: nurse
    position: { x: 7.1, y: 5.6 }     # 1.1 m from where the courier stops
objects:
  prescription: { state: in-storage, holder: medicine_shelf }
expect: { dispense_medicine: robot_dispenses }
