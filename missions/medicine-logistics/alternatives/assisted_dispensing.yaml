# The patient cannot take the pills alone (the record says `needs-help` or
# `bedridden`) and no nurse is in the room: the courier calls a dispensing
# assistant robot (a role the main mission does not have), which comes to the
# bedside, takes the medicine from the unlocked drawer and puts the pills and
# water on the bedside table for the patient.
name: assisted_dispensing
refines: dispense_medicine
priority: 30
trigger:
  plugin: trigger-needs-help-no-nurse
  params: { patient: inpatient, room: patient_room }
  skills: [read_clinical_record, perceive_humans]

roles:
  courier:
    managed: true
  dispensing_assistant:
    managed: true
    description: mobile robot with an arm that hands pills and water to patients

root:
  task: dispense_with_assistant
  method: m_assistant
  order: sequential
  subtasks:
    - task: call_dispensing_assistant
      role: courier
      skill: call_robot
      params: { role: dispensing_assistant }
    - task: assistant_to_room
      role: dispensing_assistant
      skill: navigate
      params: { place: bedside }
    - task: unlock_for_assistant
      role: courier
      skill: operate_drawer
      params: { object: locked_drawer }
    - task: assistant_takes_medicine
      role: dispensing_assistant
      skill: pick_medicine
      params: { object: prescription, place: patient_room }
    - task: assist_intake
      method: m_intake
      order: unordered
      subtasks:
        - task: give_pills_and_water
          role: dispensing_assistant
          skill: dispense_pills
          params: { object: prescription }
        - task: relock_drawer
          role: courier
          skill: operate_drawer
          params: { object: locked_drawer }
    - task: assistant_back_to_dock
      role: dispensing_assistant
      skill: navigate
      params: { place: assistant_dock }
