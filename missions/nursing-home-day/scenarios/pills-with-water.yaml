# A self-sufficient resident with no condition on record: the
# independent-resident trigger holds (the needs-assistance one does not), so
# the robot dispenses the pills and pours the water; the check-up is the
# status conversation.
description: Self-sufficient resident with no condition on record, in the common room.
seed: 34
people:
  - id: resident
    kind: resident
    mobility: self-sufficient
    position: { x: 10.9, y: 3.5 }   # in the common room, 1 m from where the robot stops
  - id: caregiver
    kind: caregiver
    position: { x: 3.8, y: 4.2 }    # at the nurses' office, where the log is
knowledge:
  resident.conditions: ""
expect: { health_check: status_conversation, dispense_medication: pills_with_water }
