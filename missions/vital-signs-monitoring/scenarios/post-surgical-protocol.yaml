# The post-surgical and the diabetes triggers hold, the infectious-disease one
# does not; post-surgical (20) outranks diabetes (10): heart rate and
# oxygenation, then the clip is disinfected.
description: Inpatient after surgery, with diabetes, in bed.
seed: 23
people:
  - id: inpatient
    kind: inpatient
    state: needs-help
    posture: in-bed
    position: { x: 9.0, y: 5.5 }   # in the bed, 1 m from bed_side
knowledge:
  inpatient.available: "true"      # the ward's record: in the room, not in an exam
  inpatient.conditions: "post_surgical,diabetes"
expect: { collect_vital_signs: post_surgical_protocol }
