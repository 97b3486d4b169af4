# lab_arm_unloads: the arm is free. A technician is at the reception desk
# too (technician_unloads' trigger holds as well), but the arm's alternative
# has the higher priority: the transporter docks at the arm, which picks,
# scans and loads the sample into the analyzer.
description: Arm free, a technician at the reception desk.
seed: 22
people:
  - id: nurse
    kind: nurse
    position: { x: 5.9, y: 4.6 }
  - id: technician
    kind: technician
    position: { x: 14.6, y: 1.1 }    # at the reception desk, 1.2 m from laboratory
objects:
  sample: { state: with-nurse, holder: nurse }
  lab_status: arm-free
expect: { unload_sample: lab_arm_unloads }
