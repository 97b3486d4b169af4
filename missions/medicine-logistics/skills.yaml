# Skill descriptors: the plugin that implements each skill (built from
# plugins/, see docs/plugins.md), its cost model and the battery it draws.
skills:
  navigate:
    plugin: skill-navigate
    cost: navigation
    energy_per_s: 0.02        # percent of battery per second
  pick_medicine:
    plugin: skill-pick-place
    cost: { constant_s: 20 }
    energy_per_s: 0.01
  place_in_drawer:
    plugin: skill-pick-place
    cost: { constant_s: 15 }
    energy_per_s: 0.01
  wait_drawer_loaded:
    plugin: skill-wait-drawer
    cost: { constant_s: 40 }
    energy_per_s: 0.005
  wait_drawer_emptied:
    plugin: skill-wait-drawer
    cost: { constant_s: 40 }
    energy_per_s: 0.005
  operate_drawer:
    plugin: skill-operate-drawer
    cost: { constant_s: 3 }
    energy_per_s: 0.01
  authenticate_person:
    plugin: skill-authenticate-person
    cost: { constant_s: 10 }
    energy_per_s: 0.005
  recognize_face:
    plugin: skill-recognize-face
    cost: { constant_s: 3 }
    energy_per_s: 0.01
  speak:
    plugin: skill-speak
    cost: { constant_s: 30 }
    energy_per_s: 0.005
  dispense_pills:
    plugin: skill-dispense-pills
    cost: { constant_s: 25 }
    energy_per_s: 0.02
  monitor_intake:
    plugin: skill-monitor-intake
    cost: { constant_s: 60 }
    energy_per_s: 0.01
  call_robot:
    plugin: skill-call-robot
    cost: { constant_s: 2 }
    energy_per_s: 0.005
  log_event:
    plugin: skill-log-event
    cost: { constant_s: 0.5 }
    energy_per_s: 0.0
  read_clinical_record:
    plugin: builtin-knowledge    # the same built-ins as in food-delivery
    cost: { constant_s: 0.1 }
    energy_per_s: 0.0
  perceive_humans:
    plugin: builtin-perception
    cost: { constant_s: 0.5 }
    energy_per_s: 0.01
