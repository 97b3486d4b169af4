# Skill descriptors: the plugin that implements each skill, its cost model
# (navigation = route length / robot speed, or a constant duration), and the
# battery it draws.
skills:
  navigate:
    plugin: skill-navigate
    cost: navigation
    energy_per_s: 0.02        # percent of battery per second
  wait_tray_loaded:
    plugin: skill-wait-tray
    cost: { constant_s: 30 }
    energy_per_s: 0.005
  wait_tray_empty:
    plugin: skill-wait-tray
    cost: { constant_s: 30 }
    energy_per_s: 0.005
  call_robot:
    plugin: skill-call-robot
    cost: { constant_s: 2 }
    energy_per_s: 0.005
  pick_from_tray:
    plugin: skill-pick-place
    cost: { constant_s: 15 }
    energy_per_s: 0.05
  place_on_table:
    plugin: skill-pick-place
    cost: { constant_s: 25 }
    energy_per_s: 0.05
  unfold_bed_table:
    plugin: skill-unfold-bed-table
    cost: { constant_s: 20 }
    energy_per_s: 0.05
  read_clinical_record:
    plugin: builtin-knowledge
    cost: { constant_s: 0.1 }
    energy_per_s: 0.0
  perceive_humans:
    plugin: builtin-perception
    cost: { constant_s: 0.5 }
    energy_per_s: 0.01
