# Alternative 2: the inpatient needs help and is alone, so the assistant
# robot picks the meal from the carrier's tray and places it on the table.
description: Inpatient who needs help, sitting by the table, alone.
seed: 12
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
    posture: by-table
    position: { x: 0.05, y: 6.04 }
objects:
  meal: in-kitchen
  bed_table: folded
# What the carrier must choose (the rules of experiment.yaml give the same).
expect: { deliver_meal: assistant_places_meal }
