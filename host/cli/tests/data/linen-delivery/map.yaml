# The laundry (west), a corridor and the ward (east), metres.
places:
  dock:           { x: 1.5,  y: 1.0 }
  store_dock:     { x: 1.5,  y: 4.0 }
  laundry:        { x: 3.0,  y: 2.5 }
  ward_entry:     { x: 16.0, y: 2.5 }
  cupboard_front: { x: 20.0, y: 4.2 }
  cupboard_side:  { x: 20.5, y: 1.5 }

routes:
  - [dock, laundry]
  - [store_dock, laundry]
  - [laundry, ward_entry]
  - [ward_entry, cupboard_front]
  - [ward_entry, cupboard_side]

events: [linen-loaded, linen-taken]

objects:
  linen:    { state: in-laundry, holder: laundry }
  cupboard: { state: free, holder: cupboard_front, states: [locked] }

actions:
  - { name: load, object: linen, by: technician, from: [in-laundry], to: loaded, near: robot, holder: robot, duration_s: 5, event: linen-loaded }
  - { name: take, object: linen, by: nurse, from: [loaded], to: with-nurse, near: robot, holder: actor, duration_s: 3, event: linen-taken }
  - { name: open, object: cupboard, by: robot, from: [free], to: open, near: cupboard_side, duration_s: 2 }
  - { name: stow, object: linen, by: robot, from: [loaded], to: stowed, near: cupboard_front, requires: { cupboard: open }, holder: cupboard_front, duration_s: 3 }

rooms:
  laundry:  { min: [0.0, 0.0],  max: [6.0, 5.0] }
  corridor: { min: [6.0, 1.5],  max: [14.0, 3.5] }
  ward:     { min: [14.0, 0.0], max: [22.0, 6.0] }

walls:
  - { from: [0.0, 0.0], to: [6.0, 0.0] }
  - { from: [0.0, 5.0], to: [6.0, 5.0] }
  - { from: [0.0, 0.0], to: [0.0, 5.0] }
  - { from: [6.0, 0.0], to: [6.0, 1.5] }
  - { from: [6.0, 3.5], to: [6.0, 5.0] }
  - { from: [6.0, 1.5], to: [14.0, 1.5] }
  - { from: [6.0, 3.5], to: [14.0, 3.5] }
  - { from: [14.0, 0.0], to: [14.0, 1.5] }
  - { from: [14.0, 3.5], to: [14.0, 6.0] }
  - { from: [14.0, 0.0], to: [22.0, 0.0] }
  - { from: [14.0, 6.0], to: [22.0, 6.0] }
  - { from: [22.0, 0.0], to: [22.0, 6.0] }
