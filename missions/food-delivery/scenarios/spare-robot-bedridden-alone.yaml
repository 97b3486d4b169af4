# bedridden-alone with a spare assistant robot (turtlebot5) in the charging
# bay: under the mission's on_robot_loss policy it takes over the role of a
# lost robot. Alternative 3: the inpatient cannot leave the bed and is alone; the
# assistant robot unfolds the bed table and places the meal on it.
description: Bedridden inpatient in bed, alone; a spare assistant robot waits in the charging bay.
seed: 13
robots:
  turtlebot1: { place: home }
  turtlebot2: { place: assistant_dock, theta: 3.14 }
  turtlebot3: { x: 1.8, y: -5.8, theta: 0.0 }
  turtlebot4: { x: -1.0, y: -2.3, theta: 0.0 }
  turtlebot5: { x: -1.0, y: -0.6, theta: 1.57 }
people:
  - id: kitchen_assistant
    kind: kitchen_assistant
    position: { x: -1.45, y: -7.72 }
  - id: inpatient
    kind: inpatient
    state: bedridden
    posture: in-bed
    position: { x: -0.21, y: 3.42 }
objects:
  meal: in-kitchen
  bed_table: folded
# What the carrier must choose (the rules of experiment.yaml give the same).
expect: { deliver_meal: bed_table_service }
