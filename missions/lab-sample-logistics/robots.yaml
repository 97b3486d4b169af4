# Robots of the hospital and its laboratory. Values are illustrative.
robots:
  - id: transporter1
    model: drawer-bot
    max_speed: 0.5           # m/s
    skills: [navigate, authenticate_person, operate_drawer, log_event, call_robot,
             perceive_humans, query_lab_status]
    battery: 80              # percent
    pose: { place: transporter_dock }
    state: ready
  - id: transporter2
    model: drawer-bot
    max_speed: 0.5
    skills: [navigate, authenticate_person, operate_drawer, log_event, call_robot,
             perceive_humans, query_lab_status]
    battery: 95
    pose: { place: laboratory }
    state: busy              # on another delivery: not a candidate
  - id: lab_arm1
    model: fixed-arm
    max_speed: 0.1           # bolted next to the analyzers: no navigate skill, never used
    skills: [pick_sample, scan_barcode, load_analyzer]
    battery: 100             # mains powered
    pose: { place: arm_station }
    state: ready
  - id: lab_rover1
    model: mobile-gripper
    max_speed: 0.3
    skills: [navigate, pick_sample]
    battery: 70
    pose: { place: lab_storage }
    state: ready
