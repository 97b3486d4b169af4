# Alternative 2 (paper, Figure 4): the inpatient cannot take the meal and is
# alone, so the carrier calls an assistant robot that takes the meal from the
# tray and puts it on the table.
name: assistant_places_meal
refines: deliver_meal
priority: 20
trigger:
  plugin: trigger-needs-help-alone
  params: { patient: inpatient, room: patient_room }
  skills: [read_clinical_record, perceive_humans]

roles:
  carrier:
    managed: true
  assistant_robot:
    managed: true
    description: robot with an arm that moves dishes

root:
  task: deliver_meal_alt_2
  method: m_deliver
  order: sequential
  subtasks:
    - task: call_assistant_robot
      method: m_assistant
      order: sequential
      subtasks:
        - task: invoke_assistant
          role: carrier
          skill: call_robot
          params: { role: assistant_robot }
        - task: navigate_to_room
          role: assistant_robot
          skill: navigate
          params: { place: handover_point }   # beside the carrier waiting at the door
    - task: meal_unload
      method: m_unload
      order: unordered
      subtasks:
        - task: wait_unload
          role: carrier
          skill: wait_tray_empty
          params: { object: meal }
        - task: take_dishes
          method: m_take
          order: sequential
          subtasks:
            - task: take_from_tray
              role: assistant_robot
              skill: pick_from_tray
              params: { object: meal }
            - task: put_on_table
              role: assistant_robot
              skill: place_on_table
              params: { object: meal, place: patient_table }
