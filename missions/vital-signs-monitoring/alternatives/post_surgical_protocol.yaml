# Post-surgical condition: heart rate and blood oxygenation only. The
# oxygenation clip touches the patient, so the actuators are disinfected.
name: post_surgical_protocol
refines: collect_vital_signs
priority: 20
trigger:
  plugin: trigger-post-surgical
  params: { patient: inpatient, condition: post_surgical }
  skills: [read_clinical_record]

roles:
  vitals_robot:
    managed: true

root:
  task: collect_post_surgical_signs
  method: m_post_surgical
  order: sequential
  subtasks:
    - task: measure_heart_rate
      role: vitals_robot
      skill: measure_vital_sign
      params: { object: heart_rate }
    - task: measure_oxygenation
      role: vitals_robot
      skill: measure_vital_sign
      params: { object: blood_oxygenation }
    - task: disinfect_actuators
      role: vitals_robot
      skill: disinfect_actuators
      params: { object: oximeter_clip }
