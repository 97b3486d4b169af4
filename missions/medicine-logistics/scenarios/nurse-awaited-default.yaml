# nurse_dispenses as the default: the patient is away for an examination
# (no inpatient in the world, so the robots get no clinical record for
# `inpatient`) and no nurse is in the room when the courier arrives: no
# trigger holds. The courier waits in the room; a nurse comes from the
# corridor at 160 s, is authenticated and takes the medicine for the patient.
description: Patient away, no record; the nurse arrives after the decision.
seed: 34
people:
  - id: nurse
    kind: nurse
    position: { x: 12.0, y: 0.0 }    # in the corridor
    schedule:
      - { at_s: 160, enter: true }
      - { at_s: 160, go_to: { x: 7.1, y: 5.6 } }
objects:
  prescription: { state: in-storage, holder: medicine_shelf }
expect: { dispense_medicine: nurse_dispenses }
