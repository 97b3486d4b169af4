# No condition on record: heart rate and body temperature, contact-free.
# Also the default when no trigger holds, i.e. for a condition that no other
# alternative covers (until one is deployed for it).
name: standard_protocol
refines: collect_vital_signs
priority: 0
default: true
trigger:
  plugin: trigger-no-special-condition
  params: { patient: inpatient }
  skills: [read_clinical_record]

roles:
  vitals_robot:
    managed: true

root:
  task: collect_standard_signs
  method: m_standard
  order: sequential
  subtasks:
    - task: measure_heart_rate
      role: vitals_robot
      skill: measure_vital_sign
      params: { object: heart_rate }
    - task: measure_temperature
      role: vitals_robot
      skill: measure_vital_sign
      params: { object: body_temperature }
