# A ward corridor: the nurse station, one patient room (door and bed side),
# the sterilization bay and the charging bay (world frame, metres).
places:
  nurse_station:     { x: 0.0,  y: 0.0 }
  charging_dock:     { x: -3.0, y: 0.0 }
  corridor:          { x: 6.0,  y: 0.0 }
  room_door:         { x: 6.0,  y: 2.4 }   # just inside the patient room
  bed_side:          { x: 8.0,  y: 5.5 }   # beside the bed, within reach of the patient
  sterilization_bay: { x: 12.5, y: 0.0 }

routes:
  - [nurse_station, charging_dock]
  - [nurse_station, corridor]
  - [corridor, room_door]
  - [room_door, bed_side]
  - [corridor, sterilization_bay]

# The world's observable events (reported by the simulated people); a
# human task's `done_when` names one.
events: [patient-ready]

# What the robot and the patient act on (docs/mission-format.md, "objects and
# actions"). Each vital sign is a reading taken from the inpatient, so the
# robot must stand within 1.5 m of them (`near: holder`); the glucometer, the
# oximeter clip and the robot's hull are the robot's own equipment.
objects:
  wristband:         { state: unscanned, holder: inpatient }   # the patient's barcode
  sleeve:            { state: down, holder: inpatient }        # rolled up = ready for the cuff
  heart_rate:        { state: due, holder: inpatient }
  blood_pressure:    { state: due, holder: inpatient }
  body_temperature:  { state: due, holder: inpatient }
  blood_oxygenation: { state: due, holder: inpatient }
  blood_glucose:     { state: due, holder: inpatient }
  glucometer:        { state: ready, per_robot: true }
  oximeter_clip:     { state: ready, per_robot: true }
  robot_hull:        { state: in-service, per_robot: true }
  vital_signs_chart: { state: check-due, holder: nurse_station }

actions:
  # identify_patient: the robot reads the wristband at the bed side
  - { name: scan, object: wristband, by: robot, from: [unscanned], to: scanned, near: holder, duration_s: 3 }
  # patient_gets_ready (done_when: patient-ready): once identified, the
  # patient rolls up the sleeve for the robot standing beside the bed
  - name: roll_up
    object: sleeve
    by: inpatient
    from: [down]
    to: rolled-up
    near: robot
    requires: { wristband: scanned }
    duration_s: 6
    event: patient-ready
  # collect_vital_signs: one reading per sign, at the patient
  - { name: measure, object: heart_rate,        by: robot, from: [due], to: measured, near: holder, duration_s: 20 }
  - { name: measure, object: blood_pressure,    by: robot, from: [due], to: measured, near: holder, duration_s: 30 }
  - { name: measure, object: body_temperature,  by: robot, from: [due], to: measured, near: holder, duration_s: 10 }
  - { name: measure, object: blood_oxygenation, by: robot, from: [due], to: measured, near: holder, duration_s: 20 }
  - { name: measure, object: blood_glucose,     by: robot, from: [due], to: measured, near: holder, duration_s: 30 }
  # the actuators that touched the patient are disinfected on the spot
  - { name: disinfect, object: glucometer,    by: robot, from: [], to: disinfected, duration_s: 15 }
  - { name: disinfect, object: oximeter_clip, by: robot, from: [], to: disinfected, duration_s: 15 }
  # after an infectious patient: the whole robot, in the sterilization bay
  - { name: sterilize, object: robot_hull, by: robot, from: [in-service], to: sterilized, near: sterilization_bay, duration_s: 60 }
  # mark_check_done: the chart in the ward's information system
  - { name: update, object: vital_signs_chart, by: robot, from: [check-due], to: check-done, duration_s: 1 }

# Geometry of the simulated ward (owned by the simulation; see
# docs/scenario-format.md). A corridor y -1.5..1.5 runs west-east: the
# charging bay opens onto it at its west end and the sterilization bay at its
# east end through 1.4 m doors; the nurse station is its open west part. The
# patient room lies north of it, entered through a 1.6 m door (x 5.2..6.8).
# The bed, head against the room's east wall, is drawn as walls: an obstacle.
rooms:
  charging_bay:      { min: [-5.0, -1.5], max: [-1.5, 1.5] }
  nurse_station:     { min: [-1.5, -1.5], max: [2.0, 1.5] }
  corridor:          { min: [2.0, -1.5],  max: [10.5, 1.5] }
  sterilization_bay: { min: [10.5, -1.5], max: [14.0, 1.5] }
  patient_room:      { min: [3.0, 1.5],   max: [10.5, 8.0] }

walls:
  # south side of the whole floor
  - { from: [-5.0, -1.5], to: [14.0, -1.5] }
  # north side: charging bay, nurse station, corridor (door x 5.2..6.8), sterilization bay
  - { from: [-5.0, 1.5], to: [5.2, 1.5] }
  - { from: [6.8, 1.5], to: [14.0, 1.5] }
  # west and east ends
  - { from: [-5.0, -1.5], to: [-5.0, 1.5] }
  - { from: [14.0, -1.5], to: [14.0, 1.5] }
  # charging bay door (y -0.7..0.7)
  - { from: [-1.5, -1.5], to: [-1.5, -0.7] }
  - { from: [-1.5, 0.7], to: [-1.5, 1.5] }
  # sterilization bay door (y -0.7..0.7)
  - { from: [10.5, -1.5], to: [10.5, -0.7] }
  - { from: [10.5, 0.7], to: [10.5, 1.5] }
  # patient room
  - { from: [3.0, 1.5], to: [3.0, 8.0] }
  - { from: [3.0, 8.0], to: [10.5, 8.0] }
  - { from: [10.5, 1.5], to: [10.5, 8.0] }
  # the bed, head against the east wall
  - { from: [8.6, 4.9], to: [10.4, 4.9] }
  - { from: [10.4, 4.9], to: [10.4, 6.1] }
  - { from: [10.4, 6.1], to: [8.6, 6.1] }
  - { from: [8.6, 6.1], to: [8.6, 4.9] }
