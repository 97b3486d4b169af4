# The experiment of lab-sample logistics (docs/experiment.md,
# "experiment.yaml"): who unloads the sample in the laboratory, decided by
# the transporter when it arrives there, against what the lab's status
# board and the people at the reception desk say at that moment.

decisions:
  - task: unload_sample
    rules:
      # The arm is free: it unloads (priority 20), a technician or not.
      - when: { lab_status: arm-free }
        expect: lab_arm_unloads
      # A technician at the desk (priority 10) outranks the lab assistant.
      - when: { technician: present }
        expect: technician_unloads
      - when: { lab_status: busy-assistant-free }
        expect: assistant_robot_unloads
      # No trigger holds: the default, the transporter waits for a technician.
      - expect: technician_unloads

observe:
  lab_status: { object: lab_status }
  technician: { anyone_in: laboratory, kinds: [technician], yes: present, no: absent }

description: "lab {lab_status}, technician {technician} when the transporter decides"

areas:
  # A person's actions on the robot need them within 1.5 m of it, and the
  # robot stops up to 0.3 m short of its place: so every point of an area
  # lies within 1.2 m of the place the robot drives to.
  # By the nurse's bed in PC room 2, beside where the transporter stops (pc_room_2).
  by_the_bed: { min: [5.6, 4.3], max: [5.9, 4.8] }
  # At the reception desk, beside the transporter at `laboratory`.
  at_the_desk: { min: [14.5, 0.75], max: [15.5, 1.05] }

people:
  - id: nurse
    kind: nurse
    at: { area: by_the_bed }

factors:
  # What the lab's status board says.
  - name: lab
    levels:
      - { weight: 1, objects: { lab_status: arm-free } }
      - { weight: 1, objects: { lab_status: arm-busy } }
      - { weight: 1, objects: { lab_status: busy-assistant-free } }
  # A technician at the desk from the start, or one who comes in from the
  # lab's back door 60-240 s into the run: before the transporter arrives
  # (about 120-250 s) or after it has decided, when it waits at the desk.
  - name: technician
    levels:
      - weight: 1
        people:
          - id: technician
            kind: technician
            at: { area: at_the_desk }
      - weight: 2
        people:
          - id: technician
            kind: technician
            at: { area: at_the_desk }
            moves_at_s: [60, 240]
            comes: { x: 20.0, y: -4.0 }

robots:
  transporter1: anywhere               # the transporter that takes the role
  transporter2: fixed                  # busy elsewhere, parked in the dock bay
  lab_arm1: fixed                      # bolted beside the analyzer
  lab_rover1: { rooms: [laboratory] }  # the lab's assistant robot
