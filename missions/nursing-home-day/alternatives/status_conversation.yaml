# Check-up for residents without a special condition on record: a short
# conversation about their status and whether they need help. The default,
# also for a condition no other alternative covers.
name: status_conversation
refines: health_check
priority: 0
default: true
trigger:
  plugin: trigger-no-special-condition
  params: { patient: resident }
  skills: [read_clinical_record]

roles:
  care_robot:
    managed: true

root:
  task: talk_about_status
  method: m_status
  order: sequential
  subtasks:
    - task: ask_status
      role: care_robot
      skill: converse
      params: { message: how_are_you }
    - task: ask_need_help
      role: care_robot
      skill: converse
      params: { message: need_assistance }
