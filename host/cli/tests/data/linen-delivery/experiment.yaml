# The experiment of linen delivery (docs/experiment.md, "experiment.yaml"):
# is a nurse on the ward when the linen robot arrives there?
decisions:
  - task: hand_over_linen
    rules:
      - when: { nurse: present }
        expect: give_to_nurse
      - expect: stow_in_cupboard

observe:
  nurse: { anyone_in: ward, kinds: [nurse], yes: present, no: absent }

description: "a nurse {nurse} on the ward when the linen robot arrives"

areas:
  # Where the laundry worker stands: within reach (1.5 m) of the robot at
  # `laundry` (3.0, 2.5), off its way from the dock.
  laundry_corner: { min: [2.6, 3.2], max: [3.4, 3.8] }
  # Within reach of the robot at `ward_entry` (16.0, 2.5).
  by_the_entry: { min: [16.0, 3.2], max: [16.7, 3.7] }

people:
  - id: laundry_worker
    kind: technician
    at: { area: laundry_corner }

factors:
  - name: nurse
    levels:
      - weight: 1
        people:
          - id: ward_nurse
            kind: nurse
            at: { area: by_the_entry }
      - weight: 1

robots:
  linenbot: { rooms: [laundry] }
  stackbot: fixed
