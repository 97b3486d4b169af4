# The nursing home's robots. Values are illustrative; the robots are
# simulated as TurtleBot3 bases (sim/sim/src/model.rs), so `max_speed` is at
# most the model's top speed.
robots:
  - id: carebot1
    model: burger            # social service robot on a TurtleBot3 burger base
    max_speed: 0.22          # m/s
    skills: [navigate, speak, converse, show_pictures, send_alert, dispense_pills,
             pour_water, record_activity, read_clinical_record]
    battery: 75              # percent
    pose: { place: robot_dock }
    state: ready
  - id: uv_cleaner1
    model: waffle            # UV lamp on a TurtleBot3 waffle base
    max_speed: 0.2
    skills: [navigate, uv_disinfect]   # the night-time cleaning robot: not a candidate
    battery: 100
    pose: { place: cleaner_dock }
    state: ready
