# A resident with no condition on record who needs help: only the
# no-special-condition trigger holds for the check-up, so the robot talks
# about the resident's status; the nurse gives the pills.
description: Resident with no condition on record who needs help, nurse in the common room.
seed: 35
people:
  - id: resident
    kind: resident
    mobility: needs-help
    position: { x: 10.9, y: 3.5 }   # in the common room, 1 m from where the robot stops
  - id: nurse
    kind: nurse
    position: { x: 9.2, y: 3.8 }    # the nurse on duty in the common room
  - id: caregiver
    kind: caregiver
    position: { x: 3.8, y: 4.2 }    # at the nurses' office, where the log is
knowledge:
  resident.conditions: ""
expect: { health_check: status_conversation, dispense_medication: nurse_administers }
