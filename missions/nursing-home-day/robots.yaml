# The nursing home's robots. Values are illustrative.
robots:
  - id: carebot1
    model: social-service
    max_speed: 0.3           # m/s
    skills: [navigate, speak, converse, show_pictures, send_alert, dispense_pills,
             pour_water, record_activity, read_clinical_record]
    battery: 75              # percent
    pose: { place: robot_dock }
    state: ready
  - id: uv_cleaner1
    model: uv-lamp
    max_speed: 0.2
    skills: [navigate, uv_disinfect]   # the night-time cleaning robot: not a candidate
    battery: 100
    pose: { place: robot_dock }
    state: ready
