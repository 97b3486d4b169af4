# The robot inventory the coordinator forms coalitions from.
robots:
  - id: turtlebot1
    model: burger
    max_speed: 0.22          # m/s (TurtleBot3 burger)
    skills: [navigate, wait_tray_loaded, wait_tray_empty, call_robot,
             read_clinical_record, perceive_humans]
    battery: 95              # percent
    pose: { place: home }
    state: ready
  - id: turtlebot2
    model: waffle
    max_speed: 0.26          # m/s (TurtleBot3 waffle)
    skills: [navigate, pick_from_tray, place_on_table, unfold_bed_table,
             read_clinical_record, perceive_humans]
    battery: 90
    pose: { x: 6.0, y: 7.0, theta: 3.14 }
    state: ready
  - id: turtlebot3
    model: burger
    max_speed: 0.22
    skills: [navigate, wait_tray_loaded, wait_tray_empty, call_robot,
             read_clinical_record, perceive_humans]
    battery: 12              # too low for the mission's 20 % minimum
    pose: { place: kitchen }
    state: ready
  - id: turtlebot4
    model: waffle
    max_speed: 0.26
    skills: [navigate, pick_from_tray, place_on_table]
    battery: 100
    pose: { place: home }
    state: charging
  - id: turtlebot5           # a spare assistant: scenario spare-robot-bedridden-alone brings it
    model: waffle
    max_speed: 0.26
    skills: [navigate, pick_from_tray, place_on_table, unfold_bed_table,
             read_clinical_record, perceive_humans]
    battery: 100
    pose: { x: -1.0, y: -0.6, theta: 1.57 }
    state: ready
