# Alternative 1: a bedridden inpatient with a nurse present; the nurse
# takes the meal from the tray.
description: Bedridden inpatient in bed, nurse by the table.
seed: 15
robots:
  turtlebot1: { place: home }
  turtlebot2: { place: assistant_dock, theta: 3.14 }
people:
  - id: kitchen_assistant
    kind: kitchen_assistant
    position: { x: -1.45, y: -7.72 }
  - id: inpatient
    kind: inpatient
    state: bedridden
    posture: in-bed
    position: { x: -0.21, y: 3.42 }
  - id: nurse
    kind: nurse
    position: { x: 1.87, y: 6.66 }
objects:
  meal: in-kitchen
  bed_table: folded
# What the carrier must choose (the rules of experiment.yaml give the same).
expect: { deliver_meal: tray_handover }
