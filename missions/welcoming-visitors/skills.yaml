# Skill descriptors: the plugin that implements each skill (docs/plugins.md,
# "Plugin catalogue"), its cost model and the battery it draws. Constant
# costs are at least the time the action takes in the world (map.yaml).
skills:
  navigate:
    plugin: skill-navigate
    cost: navigation
    energy_per_s: 0.02        # percent of battery per second
  recognize_face:
    plugin: skill-recognize-face
    cost: { constant_s: 3 }
    energy_per_s: 0.01
  query_admin_db:
    plugin: skill-query-admin-db
    cost: { constant_s: 1 }
    energy_per_s: 0.0
  speak:
    plugin: skill-speak
    cost: { constant_s: 15 }
    energy_per_s: 0.005
  display_route:
    plugin: skill-display-route
    cost: { constant_s: 30 }
    energy_per_s: 0.01
  send_notification:
    plugin: skill-send-notification
    cost: { constant_s: 1 }
    energy_per_s: 0.0
  call_robot:
    plugin: skill-call-robot
    cost: { constant_s: 2 }
    energy_per_s: 0.005
  perceive_humans:
    plugin: builtin-perception   # the same built-in as in food-delivery
    cost: { constant_s: 0.5 }
    energy_per_s: 0.01
