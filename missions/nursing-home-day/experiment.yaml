# The experiment of a nursing-home day (docs/experiment.md,
# "experiment.yaml"): the care robot's two choices, the check-up and how
# the medication is given, against the resident's record as the robot
# reads it when it decides.

decisions:
  - task: health_check
    rules:
      - when: { conditions: { lists: cognitive_decline } }
        expect: cognitive_screening                 # priority 20
      - when: { conditions: { lists: [heart_failure, diabetes] } }
        expect: chronic_condition_questionnaire     # priority 10
      # No condition on record (its trigger), or one no alternative covers
      # (the default).
      - expect: status_conversation
  - task: dispense_medication
    rules:
      - when: { mobility: [needs-help, bedridden] }
        expect: nurse_administers                   # priority 20
      # Self-sufficient (its trigger), or no mobility on record (the default).
      - expect: pills_with_water

observe:
  conditions: { fact: resident.conditions }
  mobility: { mobility_of: resident }

description: "resident {mobility}, conditions {conditions}"

areas:
  # In the common room, within reach of the care robot at `common_room`.
  by_the_robot: { min: [10.6, 3.3], max: [11.2, 3.9] }
  # The nurse on duty in the common room.
  nurse_corner: { min: [8.9, 3.6], max: [9.3, 4.0] }
  # At the nurses' office, where the medication log is.
  at_the_office: { min: [3.6, 4.1], max: [3.9, 4.4] }

people:
  - id: resident
    kind: resident
    mobility: { self-sufficient: 1, needs-help: 1, bedridden: 1, ~: 1 }   # `~`: not on record
    at: { area: by_the_robot }
  - id: nurse
    kind: nurse
    at: { area: nurse_corner }
  - id: caregiver
    kind: caregiver
    at: { area: at_the_office }

knowledge:
  resident.conditions:
    ~: 1                                # not on record
    "": 1                               # on record, empty
    heart_failure: 1
    diabetes: 1
    cognitive_decline: 1
    "cognitive_decline,diabetes": 1
    arthritis: 1                        # a condition no check-up covers

robots:
  carebot1: anywhere
  uv_cleaner1: anywhere                 # the night-time cleaner, idle: it makes way
