# Robots of the hospital. Values are illustrative (RoboMAX names no models).
robots:
  - id: courier1
    model: drawer-bot
    max_speed: 0.5           # m/s
    skills: [navigate, wait_drawer_loaded, wait_drawer_emptied, operate_drawer,
             authenticate_person, recognize_face, speak, dispense_pills,
             monitor_intake, call_robot, log_event, read_clinical_record,
             perceive_humans]
    battery: 90              # percent
    pose: { place: courier_dock }
    state: ready
  - id: pharmacy_arm
    model: fixed-arm
    max_speed: 0.1           # bolted to the bench: no navigate skill, so never used
    skills: [pick_medicine, place_in_drawer]
    battery: 100             # mains powered
    pose: { place: pharmacy }
    state: ready
  - id: helper1
    model: mobile-arm
    max_speed: 0.3
    skills: [navigate, pick_medicine, dispense_pills]
    battery: 80
    pose: { place: assistant_dock }
    state: ready
