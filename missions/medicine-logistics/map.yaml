# Pharmacy, corridor, one patient room and the robots' docks (world frame, metres).
#
# The courier docks in a bay (x -2..2, y -2..2); the pharmacy storage room
# lies south of it and the corridor (y -1.5..1.5) east of it, each through a
# 1.4 m door gap. The patient room opens onto the corridor from the north
# (door x 7.3..8.7); the dispensing assistant robot parks at the corridor's
# east end. In the pharmacy the storage arm stands between the medicine
# shelf and the spot where the courier is loaded (`pharmacy`).
places:
  courier_dock:   { x: 0.0,  y: 0.0 }
  pharmacy:       { x: -0.5, y: -5.0 }   # where the courier is loaded, 1.2 m from the arm
  medicine_shelf: { x: 1.4,  y: -6.2 }   # the storage arm's shelf
  corridor:       { x: 8.0,  y: 0.0 }
  patient_room:   { x: 8.0,  y: 5.0 }    # where the courier waits, beside the bed
  bedside:        { x: 9.1,  y: 4.5 }    # where a dispensing assistant stands
  bedside_table:  { x: 8.7,  y: 5.6 }    # where dispensed pills are put for the patient
  assistant_dock: { x: 14.0, y: 0.0 }

routes:
  - [courier_dock, pharmacy]
  - [pharmacy, medicine_shelf]
  - [courier_dock, corridor]
  - [corridor, patient_room]
  - [corridor, bedside]
  - [corridor, assistant_dock]
  - [patient_room, bedside]
  - [patient_room, bedside_table]
  - [bedside, bedside_table]

# The world's observable events (emitted by the actions below); a human
# task's `done_when` names one.
events: [medicine-loaded, medicine-taken, pills-dispensed, pills-taken]

# The objects of the world and their start states (a scenario may override them).
objects:
  # Every robot's own secure drawer. It starts open: the courier sets off to
  # be loaded and locks it at the pharmacy (`lock_drawer`).
  locked_drawer: { state: open, per_robot: true }
  # The patient's prescribed medicine, on the storage arm's shelf.
  prescription:  { state: in-storage, holder: medicine_shelf }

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
  # skill `pick_medicine`: the storage arm takes the medicine from its shelf,
  # or a dispensing assistant takes it out of the open drawer of the courier
  # it stands beside (the "robot at hand" is then the courier, the holder).
  - name: pick
    object: prescription
    by: robot
    from: [in-storage, in-drawer]
    to: picked
    near: holder
    requires: { locked_drawer: open }
    holder: actor
    duration_s: 10
  # skill `place_in_drawer`: the storage arm puts the medicine it holds into
  # the open drawer of the robot standing still beside it (the courier).
  - name: place
    object: prescription
    by: robot
    from: [picked]
    to: in-drawer
    near: robot
    requires: { locked_drawer: open }
    holder: robot
    duration_s: 8
    event: medicine-loaded
  # skill `dispense_pills`: the courier (from its drawer) or the assistant
  # (from its gripper) puts the pills on the bedside table.
  - name: dispense
    object: prescription
    by: robot
    from: [in-drawer, picked]
    to: dispensed
    near: bedside_table
    holder: bedside_table
    duration_s: 20
    event: pills-dispensed
  # A nurse takes the medicine out of the open drawer of the robot standing
  # still beside her (the human task `nurse_takes_medicine`).
  - name: take
    object: prescription
    by: nurse
    from: [in-drawer]
    to: with-nurse
    near: robot
    requires: { locked_drawer: open }
    holder: actor
    duration_s: 6
    event: medicine-taken
  # The patient takes the pills from the bedside table (what skill
  # `monitor_intake` watches for: the state `taken`).
  - name: swallow
    object: prescription
    by: inpatient
    from: [dispensed]
    to: taken
    near: holder
    holder: actor
    duration_s: 10
    event: pills-taken

# Geometry of the simulation (see docs/scenario-format.md). Doors are 1.4 m
# wide: a waffle (radius 0.22 m, planned with 0.12 m more) passes easily.
rooms:
  dock_bay:     { min: [-2.0, -2.0], max: [2.0, 2.0] }
  pharmacy:     { min: [-3.0, -9.0], max: [2.0, -2.0] }
  corridor:     { min: [2.0, -1.5],  max: [16.0, 1.5] }
  patient_room: { min: [5.0, 1.5],   max: [11.0, 8.0] }

walls:
  # the dock bay, with the corridor's door (x = 2, y -0.7..0.7) and the pharmacy's (y = -2, x -0.7..0.7)
  - { from: [-2.0, -2.0], to: [-2.0, 2.0] }
  - { from: [-2.0, 2.0], to: [2.0, 2.0] }
  - { from: [2.0, -2.0], to: [2.0, -0.7] }
  - { from: [2.0, 0.7], to: [2.0, 2.0] }
  # the pharmacy (its north wall is the dock bay's south side)
  - { from: [-3.0, -2.0], to: [-0.7, -2.0] }
  - { from: [0.7, -2.0], to: [2.0, -2.0] }
  - { from: [-3.0, -9.0], to: [-3.0, -2.0] }
  - { from: [-3.0, -9.0], to: [2.0, -9.0] }
  - { from: [2.0, -9.0], to: [2.0, -2.0] }
  # the corridor, with the patient room's door (x 7.3..8.7)
  - { from: [2.0, -1.5], to: [16.0, -1.5] }
  - { from: [2.0, 1.5], to: [7.3, 1.5] }
  - { from: [8.7, 1.5], to: [16.0, 1.5] }
  - { from: [16.0, -1.5], to: [16.0, 1.5] }
  # the patient room (its south wall is the corridor's north side)
  - { from: [5.0, 1.5], to: [5.0, 8.0] }
  - { from: [5.0, 8.0], to: [11.0, 8.0] }
  - { from: [11.0, 1.5], to: [11.0, 8.0] }
