# An independent patient, no nurse around: the courier recognizes the patient
# by face, dispenses the pills itself and watches that they are taken,
# alerting the nurse station otherwise.
name: robot_dispenses
refines: dispense_medicine
priority: 20
trigger:
  plugin: trigger-independent-patient
  params: { patient: inpatient, room: patient_room }
  skills: [read_clinical_record, perceive_humans]

roles:
  courier:
    managed: true

root:
  task: dispense_by_courier
  method: m_courier
  order: sequential
  subtasks:
    - task: recognize_patient
      role: courier
      skill: recognize_face
      params: { object: inpatient }
    - task: short_health_talk
      role: courier
      skill: speak
      params: { message: health_status_questions }
    - task: dispense_pills
      role: courier
      skill: dispense_pills
      params: { object: prescription }
    - task: check_pills_taken
      role: courier
      skill: monitor_intake
      params: { object: prescription }
