# Residents whose record shows cognitive decline: riddles and pictures test
# baseline capabilities, and the nurse is alerted about the outcome.
name: cognitive_screening
refines: health_check
priority: 20
trigger:
  plugin: trigger-cognitive-decline
  params: { patient: resident, condition: cognitive_decline }
  skills: [read_clinical_record]

roles:
  care_robot:
    managed: true

root:
  task: screen_cognition
  method: m_screen
  order: sequential
  subtasks:
    - task: pose_riddles
      role: care_robot
      skill: converse
      params: { message: riddles }
    - task: show_pictures
      role: care_robot
      skill: show_pictures
      params: { object: picture_set }
    - task: alert_nurse_of_result
      role: care_robot
      skill: send_alert
      params: { object: screening_result }
