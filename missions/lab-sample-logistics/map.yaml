# Patient floor (PC room 2), corridor and laboratory (world frame, metres).
#
# The transporter docks in a bay at the west end of a corridor (y -1.5..1.5);
# PC room 2 opens onto the corridor from the north through a door gap
# (x 4.3..5.7); the corridor opens into the laboratory at its east end. In
# the laboratory the reception desk is at `laboratory`, the robotic arm
# stands north of `arm_station` (where a transporter docks beside it, 1.1 m
# away) next to the analyzer's entry module, and the lab's mobile assistant
# robot parks at `lab_storage`.
places:
  transporter_dock: { x: 0.0,  y: 0.0 }
  corridor:         { x: 5.0,  y: 0.0 }
  pc_room_2:        { x: 5.0,  y: 4.0 }
  laboratory:       { x: 15.0, y: 0.0 }    # the reception desk
  lab_handover:     { x: 15.0, y: -1.2 }   # where the lab assistant meets a transporter at the desk
  arm_station:      { x: 18.0, y: 2.0 }    # a transporter docks here, beside the arm
  analyzer:         { x: 19.0, y: 3.6 }    # the analysis machine's entry module (a bench)
  lab_storage:      { x: 18.0, y: -3.0 }   # the lab assistant's parking spot

routes:
  - [transporter_dock, corridor]
  - [corridor, pc_room_2]
  - [corridor, laboratory]
  - [laboratory, lab_handover]
  - [laboratory, arm_station]
  - [laboratory, lab_storage]
  - [lab_handover, lab_storage]
  - [lab_handover, arm_station]
  - [arm_station, analyzer]

# The world's observable events (emitted by the actions below); a human
# task's `done_when` names one.
events: [sample-deposited, sample-taken, sample-picked, sample-loaded]

# The objects of the world and their start states (a scenario may override them).
objects:
  # Every robot's own secure drawer (a transporter's is the one that matters).
  locked_drawer: { state: closed, per_robot: true }
  # The barcoded sample the nurse collected on the patient floor.
  sample:        { state: with-nurse, holder: nurse }
  # The laboratory's status board, set by the scenario: arm-free | arm-busy |
  # busy-assistant-free (the arm is busy and the lab's assistant robot is free).
  lab_status:    { state: arm-free, holder: laboratory, states: [arm-busy, busy-assistant-free] }

# What robots (`by: robot`, started by a skill's act(action, object)) and
# people (by themselves, when enabled) can do to the objects.
actions:
  # skill-operate-drawer toggles the robot's own drawer.
  - name: open
    object: locked_drawer
    by: robot
    from: [closed]
    to: open
    duration_s: 2
  - name: close
    object: locked_drawer
    by: robot
    from: [open]
    to: closed
    duration_s: 2
  # The nurse puts the sample into the open drawer of the robot standing
  # still beside her (the human task `deposit_sample`).
  - name: deposit
    object: sample
    by: nurse
    from: [with-nurse]
    to: in-drawer
    near: robot
    requires: { locked_drawer: open }
    holder: robot
    duration_s: 8
    event: sample-deposited
  # A technician takes the sample out of the open drawer of the robot beside
  # them (the human task `technician_takes_sample`).
  - name: take
    object: sample
    by: technician
    from: [in-drawer]
    to: with-technician
    near: robot
    requires: { locked_drawer: open }
    holder: actor
    duration_s: 6
    event: sample-taken
  # The arm or the lab assistant (skill `pick_sample`) takes the sample out
  # of the open drawer of the transporter it stands beside.
  - name: pick
    object: sample
    by: robot
    from: [in-drawer]
    to: picked
    near: holder
    requires: { locked_drawer: open }
    holder: actor
    duration_s: 10
    event: sample-picked
  # The arm reads the sample's barcode (skill `scan_barcode`).
  - name: scan
    object: sample
    by: robot
    from: [picked]
    to: scanned
    duration_s: 3
  # The arm puts the scanned sample into the analyzer's entry module (skill `load_analyzer`).
  - name: load
    object: sample
    by: robot
    from: [scanned]
    to: in-analyzer
    near: analyzer
    holder: analyzer
    duration_s: 15
    event: sample-loaded

# Geometry of the simulation (see docs/scenario-format.md). Doors are 1.4 m
# wide: a waffle (radius 0.22 m, planned with 0.12 m more) passes easily.
rooms:
  dock_bay:     { min: [-3.0, -1.5], max: [2.0, 1.5] }
  corridor:     { min: [2.0, -1.5],  max: [12.0, 1.5] }
  pc_room_2:    { min: [2.0, 1.5],   max: [8.0, 7.0] }
  laboratory:   { min: [12.0, -5.0], max: [21.0, 5.0] }

walls:
  # the dock bay and the corridor: one strip, south and north sides (PC room 2's door x 4.3..5.7)
  - { from: [-3.0, -1.5], to: [12.0, -1.5] }
  - { from: [-3.0, 1.5], to: [4.3, 1.5] }
  - { from: [5.7, 1.5], to: [12.0, 1.5] }
  - { from: [-3.0, -1.5], to: [-3.0, 1.5] }
  # between the dock bay and the corridor, with its door (y -0.7..0.7)
  - { from: [2.0, -1.5], to: [2.0, -0.7] }
  - { from: [2.0, 0.7], to: [2.0, 1.5] }
  # PC room 2
  - { from: [2.0, 1.5], to: [2.0, 7.0] }
  - { from: [2.0, 7.0], to: [8.0, 7.0] }
  - { from: [8.0, 1.5], to: [8.0, 7.0] }
  # the laboratory (the corridor opens into it between y -1.5 and 1.5)
  - { from: [12.0, -5.0], to: [12.0, -1.5] }
  - { from: [12.0, 1.5], to: [12.0, 5.0] }
  - { from: [12.0, -5.0], to: [21.0, -5.0] }
  - { from: [12.0, 5.0], to: [21.0, 5.0] }
  - { from: [21.0, -5.0], to: [21.0, 5.0] }
