# A self-sufficient resident with heart failure: the chronic-condition trigger
# holds, the cognitive-decline one does not, so the robot runs the
# questionnaire; the resident takes the pills with the water.
description: Self-sufficient resident with heart failure, in the common room.
seed: 31
people:
  - id: resident
    kind: resident
    mobility: self-sufficient
    position: { x: 10.9, y: 3.5 }   # in the common room, 1 m from where the robot stops
  - id: caregiver
    kind: caregiver
    position: { x: 3.8, y: 4.2 }    # at the nurses' office, where the log is
knowledge:
  resident.conditions: "heart_failure"
expect: { health_check: chronic_condition_questionnaire, dispense_medication: pills_with_water }
