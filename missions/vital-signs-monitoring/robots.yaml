# Robots of the ward. RoboMAX names no models: the carts are simulated as
# TurtleBot3 bases (sim/sim/src/model.rs), so `max_speed` is at most the
# model's top speed.
robots:
  - id: vitals1
    model: burger            # vital-sign cart on a TurtleBot3 burger base
    max_speed: 0.22          # m/s
    skills: [navigate, check_availability, scan_barcode, speak, measure_vital_sign,
             sterilize, disinfect_actuators, update_record, read_clinical_record]
    battery: 85              # percent
    pose: { place: nurse_station }
    state: ready
  - id: vitals2
    model: burger
    max_speed: 0.22
    skills: [navigate, check_availability, scan_barcode, speak, measure_vital_sign,
             sterilize, disinfect_actuators, update_record, read_clinical_record]
    battery: 15              # below the mission's 25 % minimum: must recharge
    pose: { place: charging_dock }
    state: ready
  - id: porter1
    model: burger
    max_speed: 0.22
    skills: [navigate, speak]    # cannot measure anything: never a candidate
    battery: 100
    pose: { x: 0.5, y: -0.9, theta: 0.0 }   # parked beside the nurse station
    state: ready
