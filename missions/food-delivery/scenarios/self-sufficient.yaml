# Alternative 1: the inpatient eats alone and takes the meal from the tray.
description: Self-sufficient inpatient waiting by the table, no visitor.
seed: 11
robots:
  turtlebot1: { place: home }
  turtlebot2: { place: assistant_dock, theta: 3.14 }
  turtlebot3: { x: 1.8, y: -5.8, theta: 0.0 }
  turtlebot4: { x: -1.0, y: -2.3, theta: 0.0 }
people:
  - id: kitchen_assistant
    kind: kitchen_assistant
    position: { x: -1.45, y: -7.72 }
  - id: inpatient
    kind: inpatient
    state: self-sufficient
    posture: by-table
    position: { x: 0.05, y: 6.04 }
objects:
  meal: in-kitchen
  bed_table: folded
# What the carrier must choose (the rules of experiment.yaml give the same).
expect: { deliver_meal: tray_handover }
