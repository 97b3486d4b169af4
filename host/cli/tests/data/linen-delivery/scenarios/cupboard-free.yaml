description: Nobody on the ward; the cupboard is free.
seed: 2
people:
  - { id: laundry_worker, kind: technician, position: { x: 3.0, y: 3.8 } }
expect: { hand_over_linen: stow_in_cupboard }
