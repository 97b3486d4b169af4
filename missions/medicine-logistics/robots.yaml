# Robots of the hospital. Values are illustrative (RoboMAX names no models);
# the models are the simulator's (sim/sim/src/model.rs): the courier is a
# burger whose tray stands for the locked drawers, the storage arm and the
# dispensing helper are waffles with a gripper.
robots:
  - id: courier1
    model: burger
    max_speed: 0.22          # m/s (the burger's top speed)
    skills: [navigate, wait_drawer_loaded, wait_drawer_emptied, operate_drawer,
             authenticate_person, recognize_face, speak, dispense_pills,
             monitor_intake, call_robot, log_event, read_clinical_record,
             perceive_humans]
    battery: 90              # percent
    pose: { place: courier_dock }
    state: ready
  - id: pharmacy_arm
    model: waffle
    max_speed: 0.1           # bolted to the bench: it has no navigate skill and never drives
    skills: [pick_medicine, place_in_drawer]
    battery: 100             # mains powered
    pose: { x: 0.6, y: -5.5, theta: 3.14 }   # between the shelf and the loading spot
    state: ready
  - id: helper1
    model: waffle
    max_speed: 0.26          # m/s (the waffle's top speed)
    skills: [navigate, pick_medicine, dispense_pills]
    battery: 80
    pose: { place: assistant_dock }
    state: ready
