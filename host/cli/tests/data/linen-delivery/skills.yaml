skills:
  navigate:
    plugin: skill-navigate           # shipped
    cost: navigation
    energy_per_s: 0.02
  perceive_people:
    plugin: builtin-perception
    cost: { constant_s: 0.5 }
    energy_per_s: 0.01
  open_cupboard:
    plugin: skill-linen-act          # Rust, plugins/linen-act
    cost: { constant_s: 3 }
    energy_per_s: 0.01
  stow_linen:
    plugin: skill-linen-act
    cost: { constant_s: 4 }
    energy_per_s: 0.01
