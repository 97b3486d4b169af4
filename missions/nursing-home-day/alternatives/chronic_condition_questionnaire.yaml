# Residents with heart failure or diabetes: a questionnaire on the condition,
# then advice on it.
name: chronic_condition_questionnaire
refines: health_check
priority: 10
trigger:
  plugin: trigger-chronic-condition
  params: { patient: resident, conditions: "heart_failure,diabetes" }   # any of them
  skills: [read_clinical_record]

roles:
  care_robot:
    managed: true

root:
  task: questionnaire_and_advice
  method: m_questionnaire
  order: sequential
  subtasks:
    - task: run_questionnaire
      role: care_robot
      skill: converse
      params: { message: pathology_questionnaire }
    - task: give_advice
      role: care_robot
      skill: speak
      params: { message: pathology_advice }
