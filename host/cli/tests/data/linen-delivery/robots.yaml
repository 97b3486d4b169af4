robots:
  - id: linenbot
    model: burger
    max_speed: 0.22
    skills: [navigate, perceive_people, stow_linen]
    battery: 90
    pose: { place: dock }
    state: ready
  - id: stackbot
    model: waffle
    max_speed: 0.26
    skills: [navigate, open_cupboard]
    battery: 80
    pose: { place: store_dock }
    state: ready
