# Skill descriptors: the plugin that implements each skill (docs/plugins.md,
# "Plugin catalogue"), its cost model and the battery it draws. Constant
# costs are at least the time the action takes in the world (map.yaml).
skills:
  navigate:
    plugin: skill-navigate
    cost: navigation
    energy_per_s: 0.02        # percent of battery per second
  check_availability:
    plugin: skill-check-availability
    cost: { constant_s: 10 }
    energy_per_s: 0.005
  scan_barcode:
    plugin: skill-scan-barcode
    cost: { constant_s: 5 }
    energy_per_s: 0.01
  speak:
    plugin: skill-speak
    cost: { constant_s: 20 }
    energy_per_s: 0.005
  measure_vital_sign:
    plugin: skill-measure-vital-sign
    cost: { constant_s: 30 }
    energy_per_s: 0.02
  sterilize:
    plugin: skill-sterilize
    cost: { constant_s: 60 }
    energy_per_s: 0.01
  disinfect_actuators:
    plugin: skill-disinfect-actuators
    cost: { constant_s: 30 }
    energy_per_s: 0.02
  update_record:
    plugin: skill-update-record
    cost: { constant_s: 1 }
    energy_per_s: 0.0
  read_clinical_record:
    plugin: builtin-knowledge    # the same built-in as in food-delivery
    cost: { constant_s: 0.1 }
    energy_per_s: 0.0
