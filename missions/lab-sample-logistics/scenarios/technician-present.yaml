# technician_unloads by its trigger: a technician is at the reception desk
# and the arm is busy. The lab assistant robot is free as well
# (assistant_robot_unloads' trigger holds too), but the technician's
# alternative has the higher priority: the transporter authenticates the
# technician, opens the drawer, and the technician takes the sample.
description: Arm busy, lab assistant free, a technician at the reception desk.
seed: 23
people:
  - id: nurse
    kind: nurse
    position: { x: 5.9, y: 4.6 }
  - id: technician
    kind: technician
    position: { x: 14.6, y: 1.1 }
objects:
  sample: { state: with-nurse, holder: nurse }
  lab_status: busy-assistant-free
expect: { unload_sample: technician_unloads }
