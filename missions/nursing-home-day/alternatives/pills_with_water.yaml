# An independent resident: the robot dispenses the pills along with a glass
# of water, and the resident takes them. The default, also when the record
# says nothing about the resident's mobility.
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
  resident:
    managed: false
    description: the resident, who takes the pills by themselves

root:
  task: self_administered
  method: m_self
  order: sequential
  subtasks:
    - task: serve_pills
      method: m_serve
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
    - task: resident_takes_pills
      role: resident
      done_when: pills-taken   # the resident beside the robot took them with the water
