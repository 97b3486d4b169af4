# History of diabetes: blood glucose level (a finger-prick, i.e. patient
# contact, followed by disinfection of the actuators).
name: diabetes_protocol
refines: collect_vital_signs
priority: 10
trigger:
  plugin: trigger-diabetes-history
  params: { patient: inpatient, condition: diabetes }
  skills: [read_clinical_record]

roles:
  vitals_robot:
    managed: true

root:
  task: collect_glucose
  method: m_glucose
  order: sequential
  subtasks:
    - task: measure_glucose
      role: vitals_robot
      skill: measure_vital_sign
      params: { object: blood_glucose }
    - task: disinfect_actuators
      role: vitals_robot
      skill: disinfect_actuators
      params: { object: glucometer }
