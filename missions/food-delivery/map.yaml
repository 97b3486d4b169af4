# Places of the authors' Gazebo demo (world frame, metres), the route graph
# the carrier drove (home→A→B→kitchen, B→C→table, C→A→home), and the rooms
# and walls of the simulated hospital.
places:
  home:              { x: -0.2, y: -1.5 }
  waypoint_a:        { x: 4.0,  y: -1.0 }
  waypoint_b:        { x: 4.0,  y: -7.0 }
  kitchen:           { x: 0.5,  y: -7.0 }
  patient_room_door: { x: 4.0,  y: 3.0 }
  handover_point:    { x: 4.6,  y: 3.6 }   # where an assistant meets the carrier at the door
  patient_table:     { x: 2.0,  y: 6.0 }
  bed_side:          { x: 0.6,  y: 3.4 }
  assistant_dock:    { x: 6.0,  y: 7.0 }

routes:
  - [home, waypoint_a]
  - [waypoint_a, waypoint_b]
  - [waypoint_b, kitchen]
  - [waypoint_a, patient_room_door]
  - [patient_room_door, patient_table]
  - [patient_room_door, bed_side]
  - [patient_table, bed_side]
  - [assistant_dock, patient_table]
  - [assistant_dock, patient_room_door]
  - [patient_room_door, handover_point]
  - [handover_point, assistant_dock]
  - [handover_point, patient_table]
  - [handover_point, bed_side]

# The world's observable events (reported by the simulated people); a
# human task's `done_when` names one.
events: [meal-loaded, meal-taken]

# Geometry of the simulated hospital (owned by the simulation; see
# docs/scenario-format.md). A corridor x 3..5 runs south-north; the kitchen
# and the charging bay open onto it from the west through door gaps, the
# patient room spans its north end (the corridor opens into it at y = 2).
# The bed and the patient table are drawn as walls: obstacles for robots.
rooms:
  kitchen:      { min: [-2.5, -8.5], max: [3.0, -5.0] }
  charging_bay: { min: [-1.5, -3.0], max: [3.0, 0.0] }
  corridor:     { min: [3.0, -8.5],  max: [5.0, 2.0] }
  patient_room: { min: [-1.5, 2.0],  max: [7.5, 8.5] }

walls:
  # corridor, west side, with the kitchen door (y -7.7..-6.3) and the charging-bay door (y -2.1..-0.5)
  - { from: [3.0, -8.5], to: [3.0, -7.7] }
  - { from: [3.0, -6.3], to: [3.0, -2.1] }
  - { from: [3.0, -0.5], to: [3.0, 2.0] }
  # corridor, east side, and the south wall shared with the kitchen
  - { from: [5.0, -8.5], to: [5.0, 2.0] }
  - { from: [-2.5, -8.5], to: [5.0, -8.5] }
  # kitchen
  - { from: [-2.5, -8.5], to: [-2.5, -5.0] }
  - { from: [-2.5, -5.0], to: [3.0, -5.0] }
  # charging bay
  - { from: [-1.5, -3.0], to: [3.0, -3.0] }
  - { from: [-1.5, -3.0], to: [-1.5, 0.0] }
  - { from: [-1.5, 0.0], to: [3.0, 0.0] }
  # patient room (the corridor opens into it between x 3 and 5)
  - { from: [-1.5, 2.0], to: [3.0, 2.0] }
  - { from: [5.0, 2.0], to: [7.5, 2.0] }
  - { from: [-1.5, 2.0], to: [-1.5, 8.5] }
  - { from: [-1.5, 8.5], to: [7.5, 8.5] }
  - { from: [7.5, 2.0], to: [7.5, 8.5] }
  # the bed, head against the west wall
  - { from: [-1.4, 2.7], to: [0.2, 2.7] }
  - { from: [0.2, 2.7], to: [0.2, 4.1] }
  - { from: [0.2, 4.1], to: [-1.4, 4.1] }
  - { from: [-1.4, 4.1], to: [-1.4, 2.7] }
  # the patient table
  - { from: [0.6, 5.7], to: [1.3, 5.7] }
  - { from: [1.3, 5.7], to: [1.3, 6.4] }
  - { from: [1.3, 6.4], to: [0.6, 6.4] }
  - { from: [0.6, 6.4], to: [0.6, 5.7] }

# The world's objects and what people and robots do with them (see
# docs/mission-format.md, "Objects and actions"). The kitchen assistant
# loads the meal onto the tray of a carrier that drove to the kitchen; at
# the table the inpatient (self-sufficient, out of bed, still) or else a
# visitor or nurse in the room takes it — a self-sufficient inpatient in bed
# gets up and comes to the carrier; the assistant robot's arm picks it from
# the tray, places it on the table or, once unfolded, on the bed table.
objects:
  meal:      { state: in-kitchen }
  bed_table: { state: folded }

actions:
  - name: load
    object: meal
    by: kitchen_assistant
    from: [in-kitchen]
    to: on-tray
    holder: robot
    robot: { has: [tray], at: kitchen, within_m: 0.6, arrived: true }
    duration_s: [2, 5]
    event: meal-loaded
  - name: take
    object: meal
    by: [inpatient, visitor, nurse]
    who:
      - { kind: inpatient, status: [self-sufficient], posture: [standing, by-table], approach: true }
      - { kind: [visitor, nurse], in_room: patient_room, still: false }
    from: [on-tray]
    to: taken
    holder: actor
    robot: { at: patient_table, within_m: 0.6 }
    duration_s: [2, 5]
    event: meal-taken
  - name: pick
    object: meal
    by: robot
    robot: { has: [arm] }
    from: [on-tray]
    to: held
    near: holder
    reach_m: 1.2
    holder: actor
  - name: place_on_table
    object: meal
    by: robot
    robot: { has: [arm], holds: true }
    from: [held]
    to: on-table
    near: patient_table
    reach_m: 1.2
    holder: none
  - name: place_on_bed_table
    object: meal
    by: robot
    robot: { has: [arm], holds: true }
    from: [held]
    to: on-bed-table
    requires: { bed_table: unfolded }
    near: bed_side
    reach_m: 1.2
    holder: none
  - name: unfold
    object: bed_table
    by: robot
    robot: { has: [arm] }
    from: [folded]
    to: unfolded
    near: bed_side
    reach_m: 1.2
