# technician_unloads as the default: the arm is busy, the assistant robot is
# not free and nobody is in the laboratory when the transporter arrives, so
# no trigger holds. The transporter waits at the reception desk; a
# technician comes in from the back of the lab at 140 s, is authenticated
# and takes the sample.
description: Arm busy, no lab assistant, the technician arrives after the decision.
seed: 24
people:
  - id: nurse
    kind: nurse
    position: { x: 5.9, y: 4.6 }
  - id: technician
    kind: technician
    position: { x: 20.0, y: -4.0 }   # the lab's back door
    schedule:
      - { at_s: 140, enter: true }
      - { at_s: 140, go_to: { x: 14.6, y: 1.1 } }
objects:
  sample: { state: with-nurse, holder: nurse }
  lab_status: arm-busy
expect: { unload_sample: technician_unloads }
