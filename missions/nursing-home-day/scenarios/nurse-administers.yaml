# A resident with diabetes who needs help to take the pills: the robot alerts
# the nurse in the common room, who gives them while the robot pours the
# water; the check-up is the diabetes questionnaire.
description: Resident with diabetes who needs help, nurse in the common room.
seed: 33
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
  resident.conditions: "diabetes"
expect: { health_check: chronic_condition_questionnaire, dispense_medication: nurse_administers }
