# Robots at the hospital entrance. Values are illustrative.
robots:
  - id: greeter1
    model: reception-kiosk-bot
    max_speed: 0.6           # m/s
    skills: [navigate, recognize_face, query_admin_db, speak, display_route,
             send_notification, call_robot, perceive_humans]
    battery: 90              # percent
    pose: { place: entrance }
    state: ready
  - id: guide1
    model: escort-bot
    max_speed: 0.8
    skills: [navigate, speak]
    battery: 85
    pose: { place: escort_dock }
    state: ready
  - id: guide2
    model: escort-bot
    max_speed: 0.8
    skills: [navigate, speak]
    battery: 25              # below the mission's 30 % minimum
    pose: { place: escort_dock }
    state: ready
