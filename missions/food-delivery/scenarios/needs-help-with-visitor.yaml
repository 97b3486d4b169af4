# Alternative 1 again: the inpatient needs help but is not alone, so the
# visitor takes the meal from the carrier's tray.
description: Inpatient who needs help, with a visitor by the table.
seed: 14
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
    state: needs-help
    posture: in-bed
    position: { x: -0.21, y: 3.42 }
  - id: visitor
    kind: visitor
    position: { x: 1.87, y: 6.66 }
objects:
  meal: in-kitchen
  bed_table: folded
# What the carrier must choose (the rules of experiment.yaml give the same).
expect: { deliver_meal: tray_handover }
