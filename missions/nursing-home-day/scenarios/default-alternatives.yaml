# No trigger holds at either adaptable task: arthritis is a condition no
# check-up alternative covers, and the record says nothing about the
# resident's mobility. Both defaults apply: the status conversation, and the
# pills with a glass of water.
description: Resident with arthritis, mobility not on record, in the common room.
seed: 36
people:
  - id: resident
    kind: resident
    position: { x: 10.9, y: 3.5 }   # in the common room, 1 m from where the robot stops
  - id: caregiver
    kind: caregiver
    position: { x: 3.8, y: 4.2 }    # at the nurses' office, where the log is
knowledge:
  resident.conditions: "arthritis"
expect: { health_check: status_conversation, dispense_medication: pills_with_water }
