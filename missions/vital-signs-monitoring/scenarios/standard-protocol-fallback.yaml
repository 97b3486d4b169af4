# No trigger holds (hypertension is not covered, and the record is not empty):
# the default, the standard protocol, applies.
description: Inpatient with hypertension, a condition no alternative covers, in bed.
seed: 25
people:
  - id: inpatient
    kind: inpatient
    state: needs-help
    posture: in-bed
    position: { x: 9.0, y: 5.5 }   # in the bed, 1 m from bed_side
knowledge:
  inpatient.available: "true"      # the ward's record: in the room, not in an exam
  inpatient.conditions: "hypertension"
expect: { collect_vital_signs: standard_protocol }
