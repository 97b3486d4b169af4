# The infectious-disease and the diabetes triggers both hold; the
# infectious-disease protocol (priority 30) outranks the diabetes one (10):
# four signs, then the robot is sterilized.
description: Inpatient with an infectious disease and diabetes, in bed.
seed: 22
people:
  - id: inpatient
    kind: inpatient
    state: needs-help
    posture: in-bed
    position: { x: 9.0, y: 5.5 }   # in the bed, 1 m from bed_side
knowledge:
  inpatient.available: "true"      # the ward's record: in the room, not in an exam
  inpatient.conditions: "infectious_disease,diabetes"
expect: { collect_vital_signs: infectious_disease_protocol }
