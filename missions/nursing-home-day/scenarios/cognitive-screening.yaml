# A resident with cognitive decline and diabetes who needs help: the
# cognitive-decline trigger (priority 20) and the chronic-condition one (10)
# both hold, the screening wins; the nurse gives the pills.
description: Resident with cognitive decline and diabetes who needs help, nurse in the common room.
seed: 32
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
  resident.conditions: "cognitive_decline,diabetes"
expect: { health_check: cognitive_screening, dispense_medication: nurse_administers }
