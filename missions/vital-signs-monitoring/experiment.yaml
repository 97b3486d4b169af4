# The experiment of vital-signs monitoring (docs/experiment.md,
# "experiment.yaml"): which vital signs the robot collects, against the
# inpatient's clinical condition on record when it decides at the bed.

decisions:
  - task: collect_vital_signs
    rules:
      - when: { conditions: { lists: infectious_disease } }
        expect: infectious_disease_protocol   # priority 30
      - when: { conditions: { lists: post_surgical } }
        expect: post_surgical_protocol        # priority 20
      - when: { conditions: { lists: diabetes } }
        expect: diabetes_protocol             # priority 10
      # No condition on record (its trigger), or one no protocol covers
      # (the default).
      - expect: standard_protocol

observe:
  conditions: { fact: inpatient.conditions }
  mobility: { mobility_of: inpatient }

description: "inpatient {mobility} in bed, conditions {conditions}"

areas:
  # Inside the bed's frame (x 8.6..10.4, y 4.9..6.1), the 0.25 m disc 0.05 m
  # off its walls, within reach of the robot at `bed_side`.
  in_bed: { min: [8.9, 5.2], max: [9.3, 5.8] }

people:
  - id: inpatient
    kind: inpatient
    mobility: { self-sufficient: 1, needs-help: 2, bedridden: 1 }
    at: { posture: in-bed, area: in_bed, free: false }

knowledge:
  inpatient.available: "true"           # the ward's record: in the room, not in an exam
  inpatient.conditions:
    ~: 1                                # not on record
    "": 1                               # on record, empty
    infectious_disease: 1
    post_surgical: 1
    diabetes: 1
    "infectious_disease,diabetes": 1
    "post_surgical,diabetes": 1
    hypertension: 1                     # a condition no protocol covers

robots:
  vitals1: anywhere
  vitals2: { rooms: [charging_bay] }    # recharging: its battery is below the mission's minimum
  porter1: anywhere
