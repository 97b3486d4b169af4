# An independent patient (the clinical record says `self-sufficient`; this
# outranks a nurse in the room): the courier recognizes the patient by face,
# asks a few health questions, dispenses the pills onto the bedside table
# and watches that they are taken (skill-monitor-intake fails, and with it
# the mission, when they are not taken within 600 s).
name: robot_dispenses
refines: dispense_medicine
priority: 20
trigger:
  plugin: trigger-independent-patient
  params: { patient: inpatient }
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
