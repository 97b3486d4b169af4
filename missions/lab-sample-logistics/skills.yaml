# Skill descriptors: the plugin that implements each skill (built from
# plugins/, see docs/plugins.md), its cost model and the battery it draws.
skills:
  navigate:
    plugin: skill-navigate
    cost: navigation
    energy_per_s: 0.02        # percent of battery per second
  authenticate_person:
    plugin: skill-authenticate-person
    cost: { constant_s: 10 }
    energy_per_s: 0.005
  operate_drawer:
    plugin: skill-operate-drawer
    cost: { constant_s: 3 }
    energy_per_s: 0.01
  log_event:
    plugin: skill-log-event
    cost: { constant_s: 0.5 }
    energy_per_s: 0.0
  call_robot:
    plugin: skill-call-robot
    cost: { constant_s: 2 }
    energy_per_s: 0.005
  pick_sample:
    plugin: skill-pick-place
    cost: { constant_s: 15 }
    energy_per_s: 0.02
  scan_barcode:
    plugin: skill-scan-barcode
    cost: { constant_s: 5 }
    energy_per_s: 0.01
  load_analyzer:
    plugin: skill-load-analyzer
    cost: { constant_s: 20 }
    energy_per_s: 0.02
  query_lab_status:
    plugin: skill-query-lab-status
    cost: { constant_s: 0.5 }
    energy_per_s: 0.0
  perceive_humans:
    plugin: builtin-perception   # the same built-in as in food-delivery
    cost: { constant_s: 0.5 }
    energy_per_s: 0.01
