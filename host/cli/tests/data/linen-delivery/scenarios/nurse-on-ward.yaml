description: A nurse waits on the ward by its entry.
seed: 1
people:
  - { id: laundry_worker, kind: technician, position: { x: 3.0, y: 3.8 } }
  - { id: ward_nurse, kind: nurse, position: { x: 16.6, y: 3.8 } }
expect: { hand_over_linen: give_to_nurse }
