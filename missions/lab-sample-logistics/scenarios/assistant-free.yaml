# assistant_robot_unloads: the lab's status board says the arm is busy and
# the assistant robot is free, and no technician is at the reception desk.
# The transporter calls the lab assistant, which takes the sample out of the
# drawer and carries it to the arm; the transporter leaves as soon as it has
# closed its drawer.
description: Arm busy, lab assistant robot free, nobody at the reception desk.
seed: 21
people:
  - id: nurse
    kind: nurse
    position: { x: 5.9, y: 4.6 }     # by the bed in PC room 2, 1.1 m from pc_room_2
objects:
  sample: { state: with-nurse, holder: nurse }
  lab_status: busy-assistant-free
expect: { unload_sample: assistant_robot_unloads }
