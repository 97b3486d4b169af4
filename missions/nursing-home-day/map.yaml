# The nursing home's ground floor (world frame, metres): the robots' dock,
# a hallway with the nurses' office, the common room and the dining room.
places:
  robot_dock:    { x: 0.0,  y: 0.6 }
  cleaner_dock:  { x: 0.0,  y: -1.0 }   # the UV cleaning robot's own spot
  hallway:       { x: 5.0,  y: 0.0 }
  nurses_office: { x: 4.2,  y: 3.6 }   # where the medication log is kept
  common_room:   { x: 10.0, y: 3.0 }   # where the robot meets the resident
  dining_room:   { x: 10.0, y: -3.0 }

routes:
  - [robot_dock, hallway]
  - [cleaner_dock, hallway]
  - [hallway, nurses_office]
  - [hallway, common_room]
  - [hallway, dining_room]
  - [common_room, dining_room]

# The world's observable events (reported by the simulated people); a
# human task's `done_when` names one.
events: [log-reviewed, medication-given, pills-taken]

# What the care robot and the people act on (docs/mission-format.md,
# "objects and actions"). The pills, the glass and the picture set travel
# with the robot (one of each per robot); the nurse call, the screening
# result and the medication log are the home's, kept at the nurses' office.
objects:
  picture_set:      { state: stored, per_robot: true }
  daily_pills:      { state: in-dispenser, per_robot: true }
  glass:            { state: empty, per_robot: true }
  nurse_call:       { state: idle, holder: nurses_office }
  screening_result: { state: unsent, holder: nurses_office }
  medication_log:   { state: open, holder: nurses_office }

actions:
  # health_check, cognitive screening: pictures on the screen, the result to the nurse
  - { name: show, object: picture_set, by: robot, from: [], to: shown, duration_s: 20 }
  - { name: alert, object: screening_result, by: robot, from: [unsent], to: sent, duration_s: 1 }
  # dispense_medication, an independent resident: the robot dispenses the
  # pills and pours the water; the resident beside it takes the pills
  - { name: dispense, object: daily_pills, by: robot, from: [in-dispenser], to: dispensed, duration_s: 8 }
  - { name: pour, object: glass, by: robot, from: [empty], to: full, duration_s: 10 }
  - name: take
    object: daily_pills
    by: resident
    from: [dispensed]
    to: taken
    near: robot
    requires: { glass: full }
    duration_s: 5
    event: pills-taken
  # dispense_medication, a resident who needs help: the robot calls the
  # nurse, who gives the pills from the dispenser of the robot beside her
  # (nurse_gives_medication, done_when: medication-given)
  - { name: alert, object: nurse_call, by: robot, from: [idle], to: ringing, duration_s: 1 }
  - name: administer
    object: daily_pills
    by: nurse
    from: [in-dispenser]
    to: given
    near: robot
    requires: { nurse_call: ringing }
    duration_s: 10
    event: medication-given
  # record_activity, then the caregiver reviews the log at the office
  # (caregiver_reviews_log, done_when: log-reviewed)
  - { name: record, object: medication_log, by: robot, from: [open], to: recorded, duration_s: 1 }
  - name: review
    object: medication_log
    by: caregiver
    from: [recorded]
    to: reviewed
    near: holder
    duration_s: 10
    event: log-reviewed

# Geometry of the simulated home (owned by the simulation; see
# docs/scenario-format.md). The dock is the open west end of a hallway
# y -2..2; the nurses' office opens onto the hallway's north side through a
# 1.4 m door (x 4.3..5.7); at the hallway's east end (x 7.5) a 1.4 m door
# leads into the common room (north) and another into the dining room
# (south), which share a 1.4 m door (x 11.5..12.9).
rooms:
  hallway:       { min: [-1.5, -2.0], max: [7.5, 2.0] }
  nurses_office: { min: [2.5, 2.0],   max: [6.0, 5.0] }
  common_room:   { min: [7.5, 0.0],   max: [13.0, 6.0] }
  dining_room:   { min: [7.5, -6.0],  max: [13.0, 0.0] }

walls:
  # hallway: south, west, north (the office door x 4.3..5.7)
  - { from: [-1.5, -2.0], to: [7.5, -2.0] }
  - { from: [-1.5, -2.0], to: [-1.5, 2.0] }
  - { from: [-1.5, 2.0], to: [4.3, 2.0] }
  - { from: [5.7, 2.0], to: [7.5, 2.0] }
  # nurses' office
  - { from: [2.5, 2.0], to: [2.5, 5.0] }
  - { from: [2.5, 5.0], to: [6.0, 5.0] }
  - { from: [6.0, 2.0], to: [6.0, 5.0] }
  # x = 7.5: dining room door (y -1.8..-0.4), common room door (y 0.4..1.8)
  - { from: [7.5, -6.0], to: [7.5, -1.8] }
  - { from: [7.5, -0.4], to: [7.5, 0.4] }
  - { from: [7.5, 1.8], to: [7.5, 6.0] }
  # common room and dining room (their shared door x 11.5..12.9)
  - { from: [7.5, 6.0], to: [13.0, 6.0] }
  - { from: [13.0, -6.0], to: [13.0, 6.0] }
  - { from: [7.5, -6.0], to: [13.0, -6.0] }
  - { from: [7.5, 0.0], to: [11.5, 0.0] }
  - { from: [12.9, 0.0], to: [13.0, 0.0] }
