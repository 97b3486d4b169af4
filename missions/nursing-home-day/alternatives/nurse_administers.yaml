# A resident who cannot take the pills alone: the robot alerts the nurse,
# the nurse gives the pills, the robot pours the water meanwhile.
name: nurse_administers
refines: dispense_medication
priority: 20
trigger:
  plugin: trigger-resident-needs-assistance
  params: { patient: resident }
  skills: [read_clinical_record]

roles:
  care_robot:
    managed: true
  nurse:
    managed: false
    description: the nursing-home nurse on duty

root:
  task: nurse_gives_pills
  method: m_nurse
  order: sequential
  subtasks:
    - task: call_nurse
      role: care_robot
      skill: send_alert
      params: { object: nurse_call }   # rings at the nurses' office
    - task: administer
      method: m_administer
      order: unordered
      subtasks:
        - task: nurse_gives_medication
          role: nurse
          done_when: medication-given
        - task: pour_water
          role: care_robot
          skill: pour_water
          params: { object: glass }
