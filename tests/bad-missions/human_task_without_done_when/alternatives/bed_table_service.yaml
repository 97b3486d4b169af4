# Alternative 3 (paper, Section 3, added later): a bedridden inpatient who is
# alone. The assistant robot takes the meal, unfolds the bed table over the
# bed, and places the meal on it. It outranks alternative 2, whose trigger
# also holds for a bedridden patient.
name: bed_table_service
refines: deliver_meal
priority: 30
trigger:
  plugin: trigger-bedridden-alone
  params: { patient: inpatient, room: patient_room }
  skills: [read_clinical_record, perceive_humans]

roles:
  carrier:
    managed: true
  assistant_robot:
    managed: true

root:
  task: deliver_meal_alt_3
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
        - task: serve_in_bed
          method: m_serve
          order: sequential
          subtasks:
            - task: take_from_tray
              role: assistant_robot
              skill: pick_from_tray
              params: { object: meal }
            - task: unfold_bed_table
              role: assistant_robot
              skill: unfold_bed_table
              params: { object: bed_table, place: bed_side }
            - task: put_on_bed_table
              role: assistant_robot
              skill: place_on_table
              params: { object: meal, place: bed_side }
