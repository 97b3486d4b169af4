# The experiment of food delivery (`adaptask scenarios`, `adaptask
# experiment`; the format is docs/experiment.md, "experiment.yaml"): what
# varies from case to case, what is read of the world when the carrier
# decides, and which alternative each case expects. The expectation is
# data, kept apart from the trigger plugins, so that a wrong trigger shows
# up as an adaptation failure.

# The choice that is checked: how the carrier delivers the meal. Rules are
# tried in order; the first whose `when` holds gives the expected
# alternative. A list is an order of preference: the first alternative the
# mission has when the carrier decides counts (`--alternatives`,
# `--hot-deploy`), so before alternative 3 the assistant served a
# bedridden patient alone.
decisions:
  - task: deliver_meal
    rules:
      - when: { mobility: bedridden, company: alone }
        expect: [bed_table_service, assistant_places_meal]
      - when: { mobility: needs-help, company: alone }
        expect: assistant_places_meal
      - expect: tray_handover

# What the rules read, from the world at the step the carrier reports that
# it is deciding (people who came or went count as they are then): the
# columns of cases.csv and of the per-case CSV, in this order.
observe:
  mobility: { mobility_of: inpatient }
  posture: { posture_of: inpatient }
  companions: { kinds_in: patient_room, kinds: [visitor, nurse] }
  company: { anyone_in: patient_room, kinds: [visitor, nurse], yes: accompanied, no: alone }

# Each generated scenario's `description:`.
description: "{mobility} inpatient {posture}, {companions}"
words:
  companions:
    none: alone
    nurse: with nurse in the room
    visitor: with visitor in the room
    nurse+visitor: with nurse and visitor in the room

# Where people are put: a point is drawn in the area (rounded to the
# centimetre) until it is free of walls and of the people placed before.
areas:
  kitchen_west: { min: [-2.2, -8.2], max: [-0.2, -5.3] }   # the west counters, off the carrier's way
  in_bed: { min: [-1.1, 3.0], max: [-0.1, 3.8] }           # inside the bed's frame (x -1.4..0.2, y 2.7..4.1)
  west_of_table: { min: [-0.05, 5.75], max: [0.3, 6.35] }   # the table's east side is the carrier's place
  north_of_table: { min: [0.6, 6.72], max: [1.3, 6.95] }
  south_of_table: { min: [0.6, 5.15], max: [1.3, 5.38] }
  patient_room: { room: patient_room, inset: 0.3 }

# In every case.
people:
  - id: kitchen_assistant
    kind: kitchen_assistant
    at: { area: kitchen_west }

# Drawn once per case each, in this order, before anyone is placed.
factors:
  # The inpatient's clinical state, with a posture and a spot that fit it:
  # bedridden in bed; needs help in bed or by the table; self-sufficient in
  # bed (they get up and walk to the carrier at the table) or by the table,
  # sitting or standing.
  - name: inpatient
    levels:
      - weight: 1
        people:
          - id: inpatient
            kind: inpatient
            mobility: self-sufficient
            at:
              - { weight: 1, posture: in-bed, area: in_bed, free: false }
              - weight: 2
                posture: { standing: 1, by-table: 1 }
                area: { west_of_table: 1, north_of_table: 1, south_of_table: 1 }
                clear_of_places: false
      - weight: 1
        people:
          - id: inpatient
            kind: inpatient
            mobility: needs-help
            at:
              - { weight: 1, posture: in-bed, area: in_bed, free: false }
              - weight: 1
                posture: by-table
                area: { west_of_table: 1, north_of_table: 1, south_of_table: 1 }
                clear_of_places: false
      - weight: 1
        people:
          - id: inpatient
            kind: inpatient
            mobility: bedridden
            at: { posture: in-bed, area: in_bed, free: false }
  # Company in the room: a visitor or a nurse who stays, a visitor who
  # leaves through the door, a nurse who walks in, or nobody. Whoever comes
  # or goes does so 5-30 s into the run, before the carrier (which loads
  # the meal in the kitchen and drives 13 m at 0.22 m/s) can decide at the
  # room, about 60 s in at the earliest. The moment is drawn for the ones
  # who stay too, so that each level draws as many numbers.
  - name: company
    levels:
      - weight: 1
        people:
          - id: visitor
            kind: visitor
            at: { area: patient_room, reachable_from: patient_room_door }
            moves_at_s: [5, 30]
      - weight: 1
        people:
          - id: nurse
            kind: nurse
            at: { area: patient_room, reachable_from: patient_room_door }
            moves_at_s: [5, 30]
      - weight: 1
        people:
          - id: visitor
            kind: visitor
            at: { area: patient_room, reachable_from: patient_room_door }
            moves_at_s: [5, 30]
            goes: patient_room_door
      - weight: 1
        people:
          - id: nurse
            kind: nurse
            at: { area: patient_room, reachable_from: patient_room_door }
            moves_at_s: [5, 30]
            comes: patient_room_door
      - weight: 2

# Every robot anywhere in the rooms (a room chosen by its area, a random
# heading), on or next to places too: idle robots make way for the others.
robots:
  turtlebot1: anywhere
  turtlebot2: anywhere
  turtlebot3: anywhere
  turtlebot4: anywhere
  # The spare of scenario spare-robot-bedridden-alone is not in Table 1's
  # cases; give it a start (`fixed`, `anywhere`) to have a spare in
  # `experiment --faults`.
  turtlebot5: absent

objects:
  meal: in-kitchen
  bed_table: folded

# The paper's Table 1 (Filippone et al., SEAMS 2024): 40 runs in Gazebo.
paper:
  label: paper (40 in Gazebo)
  total: 40
  completed: 33
  failures_before: 3
  failures_after: 4
  adaptation_successes: 37
  adaptation_failures: 0
