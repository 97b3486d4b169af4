# Alternative 1 (paper, Figure 3): the inpatient, or a nurse or visitor in
# the room, takes the meal from the carrier's tray.
name: tray_handover
refines: deliver_meal
priority: 10
default: true      # when no trigger holds, fall back to the tray handover
trigger:
  plugin: trigger-self-care-or-company
  params: { patient: inpatient, room: patient_room }
  skills: [read_clinical_record, perceive_humans]

roles:
  carrier:
    managed: true
  companion:
    managed: false
    description: the inpatient, or a nurse or visitor in the room

root:
  task: deliver_meal_alt_1
  method: m_deliver
  order: sequential
  subtasks:
    - task: approach_table
      role: carrier
      skill: navigate
      params: { place: patient_table }
    - task: unload_meal
      method: m_unload
      order: unordered
      subtasks:
        - task: take_from_tray
          role: companion
          done_when: meal-taken   # someone took the meal from the tray
        - task: wait_unload
          role: carrier
          skill: wait_tray_empty
          params: { object: meal }
