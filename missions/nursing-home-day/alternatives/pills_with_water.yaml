# An independent resident: the robot dispenses the pills along with a glass
# of water. The default.
name: pills_with_water
refines: dispense_medication
priority: 10
default: true
trigger:
  plugin: trigger-independent-resident
  params: { patient: resident }
  skills: [read_clinical_record]

roles:
  care_robot:
    managed: true

root:
  task: self_administered
  method: m_self
  order: unordered
  subtasks:
    - task: dispense_pills
      role: care_robot
      skill: dispense_pills
      params: { object: daily_pills }
    - task: pour_water
      role: care_robot
      skill: pour_water
      params: { object: glass }
