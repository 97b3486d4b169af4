# Robots at the hospital entrance. Values are illustrative; the robots are
# simulated as TurtleBot3 bases (sim/sim/src/model.rs), so `max_speed` is at
# most the model's top speed.
robots:
  - id: greeter1
    model: burger            # reception robot (screen, camera) on a TurtleBot3 burger base
    max_speed: 0.22          # m/s
    skills: [navigate, recognize_face, query_admin_db, speak, display_route,
             send_notification, call_robot, perceive_humans]
    battery: 90              # percent
    pose: { place: entrance }
    state: ready
  - id: guide1
    model: waffle            # escort robot on a TurtleBot3 waffle base
    max_speed: 0.26
    skills: [navigate, speak]
    battery: 85
    pose: { place: escort_dock }
    state: ready
  - id: guide2
    model: waffle
    max_speed: 0.26
    skills: [navigate, speak]
    battery: 25              # below the mission's 30 % minimum
    pose: { x: -4.0, y: 0.6, theta: 0.0 }   # the second bay of the escort dock
    state: ready
