# No condition on record: only the standard protocol's trigger holds (heart
# rate and temperature, contact-free).
description: Inpatient with no condition on record, in bed.
seed: 24
people:
  - id: inpatient
    kind: inpatient
    state: needs-help
    posture: in-bed
    position: { x: 9.0, y: 5.5 }   # in the bed, 1 m from bed_side
knowledge:
  inpatient.available: "true"      # the ward's record: in the room, not in an exam
expect: { collect_vital_signs: standard_protocol }
