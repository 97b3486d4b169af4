# Infectious disease: heart rate, blood pressure, body temperature and blood
# oxygenation; when the robot leaves the room it must be sterilized.
name: infectious_disease_protocol
refines: collect_vital_signs
priority: 30
trigger:
  plugin: trigger-infectious-disease
  params: { patient: inpatient, condition: infectious_disease }
  skills: [read_clinical_record]

roles:
  vitals_robot:
    managed: true

root:
  task: collect_infectious_signs
  method: m_infectious
  order: sequential
  subtasks:
    - task: measure_heart_rate
      role: vitals_robot
      skill: measure_vital_sign
      params: { object: heart_rate }
    - task: measure_blood_pressure
      role: vitals_robot
      skill: measure_vital_sign
      params: { object: blood_pressure }
    - task: measure_temperature
      role: vitals_robot
      skill: measure_vital_sign
      params: { object: body_temperature }
    - task: measure_oxygenation
      role: vitals_robot
      skill: measure_vital_sign
      params: { object: blood_oxygenation }
    - task: go_to_sterilization
      role: vitals_robot
      skill: navigate
      params: { place: sterilization_bay }
    - task: sterilize_robot
      role: vitals_robot
      skill: sterilize
      params: { object: robot_hull, place: sterilization_bay }
