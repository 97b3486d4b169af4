# The experiment of medicine logistics (docs/experiment.md,
# "experiment.yaml"): how the medicine is dispensed, decided by the courier
# in the patient room, against the patient's record and who is in the room
# at that moment.

decisions:
  - task: dispense_medicine
    rules:
      # The patient cannot take the pills alone and no nurse is there:
      # the dispensing assistant robot (priority 30).
      - when: { mobility: [needs-help, bedridden], nurse: absent }
        expect: assisted_dispensing
      # An independent patient: the courier dispenses (priority 20), a nurse or not.
      - when: { mobility: self-sufficient }
        expect: robot_dispenses
      # A nurse in the room (priority 10), and the default when no trigger
      # holds (the patient away, no record): the courier waits for a nurse.
      - expect: nurse_dispenses

observe:
  mobility: { mobility_of: inpatient }
  posture: { posture_of: inpatient }
  nurse: { anyone_in: patient_room, kinds: [nurse], yes: present, no: absent }

description: "inpatient {mobility} ({posture}), nurse {nurse} when the courier decides"

areas:
  # Beside the bedside table, within reach of the pills put on it and
  # within 2.5 m of the courier at `patient_room`.
  by_the_bedside_table: { min: [9.0, 6.0], max: [9.6, 6.6] }
  # Where a nurse stands, within 2.5 m of the courier.
  by_the_courier: { min: [6.8, 5.3], max: [7.4, 6.0] }

factors:
  # The inpatient's record, or the patient away for an examination (no
  # inpatient, so the robots get no record for them).
  - name: inpatient
    levels:
      - weight: 1
        people:
          - id: inpatient
            kind: inpatient
            mobility: self-sufficient
            at: { posture: by-table, area: by_the_bedside_table }
      - weight: 1
        people:
          - id: inpatient
            kind: inpatient
            mobility: needs-help
            at: { posture: by-table, area: by_the_bedside_table }
      - weight: 1
        people:
          - id: inpatient
            kind: inpatient
            mobility: bedridden
            at: { posture: in-bed, area: by_the_bedside_table }
      - weight: 1
  # A nurse in the room from the start, or one who comes from the corridor
  # 60-300 s into the run: before the courier arrives (about 110-200 s) or
  # after it has decided.
  - name: nurse
    levels:
      - weight: 1
        people:
          - id: nurse
            kind: nurse
            at: { area: by_the_courier }
      - weight: 2
        people:
          - id: nurse
            kind: nurse
            at: { area: by_the_courier }
            moves_at_s: [60, 300]
            comes: { x: 12.0, y: 0.0 }

robots:
  courier1: anywhere
  pharmacy_arm: fixed                              # bolted to the bench
  helper1: { rooms: [corridor, dock_bay] }         # the dispensing assistant robot
