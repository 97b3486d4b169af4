# Robots of the ward. Values are illustrative (RoboMAX names no models).
robots:
  - id: vitals1
    model: vitals-cart
    max_speed: 0.4           # m/s
    skills: [navigate, check_availability, scan_barcode, speak, measure_vital_sign,
             sterilize, disinfect_actuators, update_record, read_clinical_record]
    battery: 85              # percent
    pose: { place: nurse_station }
    state: ready
  - id: vitals2
    model: vitals-cart
    max_speed: 0.4
    skills: [navigate, check_availability, scan_barcode, speak, measure_vital_sign,
             sterilize, disinfect_actuators, update_record, read_clinical_record]
    battery: 15              # below the mission's 25 % minimum: must recharge
    pose: { place: charging_dock }
    state: ready
  - id: porter1
    model: tray-bot
    max_speed: 0.5
    skills: [navigate, speak]    # cannot measure anything: never a candidate
    battery: 100
    pose: { place: nurse_station }
    state: ready
