# Robots of the hospital and its laboratory. Values are illustrative; the
# models are the simulator's (sim/sim/src/model.rs): a transporter is a
# burger whose tray stands for the locked drawer, the arm and the lab's
# mobile assistant are waffles with a gripper.
robots:
  - id: transporter1
    model: burger
    max_speed: 0.22          # m/s (the burger's top speed)
    skills: [navigate, authenticate_person, operate_drawer, log_event, call_robot,
             perceive_humans, query_lab_status]
    battery: 80              # percent
    pose: { place: transporter_dock }
    state: ready
  - id: transporter2
    model: burger
    max_speed: 0.22
    skills: [navigate, authenticate_person, operate_drawer, log_event, call_robot,
             perceive_humans, query_lab_status]
    battery: 95
    pose: { x: -2.2, y: -0.8, theta: 0.0 }   # parked in the dock bay
    state: busy              # on another delivery: not a candidate
  - id: lab_arm1
    model: waffle
    max_speed: 0.1           # bolted next to the analyzer: it has no navigate skill and never drives
    skills: [pick_sample, scan_barcode, load_analyzer]
    battery: 100             # mains powered
    pose: { x: 18.0, y: 3.1, theta: -1.57 }  # beside arm_station, facing it
    state: ready
  - id: lab_rover1
    model: waffle
    max_speed: 0.26          # m/s (the waffle's top speed)
    skills: [navigate, pick_sample]
    battery: 70
    pose: { place: lab_storage }
    state: ready
