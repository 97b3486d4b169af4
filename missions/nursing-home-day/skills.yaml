# Skill descriptors: the plugin that implements each skill (docs/plugins.md,
# "Plugin catalogue"), its cost model and the battery it draws. Constant
# costs are at least the time the action takes in the world (map.yaml).
skills:
  navigate:
    plugin: skill-navigate
    cost: navigation
    energy_per_s: 0.02        # percent of battery per second
  speak:
    plugin: skill-speak
    cost: { constant_s: 20 }
    energy_per_s: 0.005
  converse:
    plugin: skill-converse
    cost: { constant_s: 120 }
    energy_per_s: 0.005
  show_pictures:
    plugin: skill-show-pictures
    cost: { constant_s: 90 }
    energy_per_s: 0.01
  send_alert:
    plugin: skill-send-alert
    cost: { constant_s: 1 }
    energy_per_s: 0.0
  dispense_pills:
    plugin: skill-dispense-pills
    cost: { constant_s: 25 }
    energy_per_s: 0.02
  pour_water:
    plugin: skill-pour-water
    cost: { constant_s: 20 }
    energy_per_s: 0.02
  record_activity:
    plugin: skill-record-activity
    cost: { constant_s: 1 }
    energy_per_s: 0.0
  uv_disinfect:
    plugin: skill-uv-disinfect
    cost: { constant_s: 600 }
    energy_per_s: 0.05
  read_clinical_record:
    plugin: builtin-knowledge    # the same built-in as in food-delivery
    cost: { constant_s: 0.1 }
    energy_per_s: 0.0
