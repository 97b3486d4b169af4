# A nurse is in the room: the courier authenticates the nurse, unlocks the
# drawer, and the nurse takes the medicine and gives it to the patient.
# The default when no trigger holds: the courier then waits in the room until
# a nurse comes (skill-authenticate-person waits up to 300 s).
name: nurse_dispenses
refines: dispense_medicine
priority: 10
default: true
trigger:
  plugin: trigger-nurse-present
  params: { room: patient_room }
  skills: [perceive_humans, recognize_face]

roles:
  courier:
    managed: true
  nurse:
    managed: false
    description: an authorized nurse, the only human allowed to open the drawer

root:
  task: dispense_by_nurse
  method: m_nurse
  order: sequential
  subtasks:
    - task: authenticate_nurse
      role: courier
      skill: authenticate_person
      params: { role: nurse }
    - task: unlock_drawer
      role: courier
      skill: operate_drawer
      params: { object: locked_drawer }
    - task: hand_over
      method: m_hand_over
      order: unordered
      subtasks:
        - task: nurse_takes_medicine
          role: nurse
          done_when: medicine-taken
        - task: wait_drawer_emptied
          role: courier
          skill: wait_drawer_emptied
          params: { object: prescription }
    - task: relock_drawer
      role: courier
      skill: operate_drawer
      params: { object: locked_drawer }
