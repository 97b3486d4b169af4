# Only the diabetes trigger holds: blood glucose, then the glucometer is
# disinfected.
description: Inpatient with a history of diabetes, in bed.
seed: 21
people:
  - id: inpatient
    kind: inpatient
    state: needs-help
    posture: in-bed
    position: { x: 9.0, y: 5.5 }   # in the bed, 1 m from bed_side
knowledge:
  inpatient.available: "true"      # the ward's record: in the room, not in an exam
  inpatient.conditions: "diabetes"
expect: { collect_vital_signs: diabetes_protocol }
