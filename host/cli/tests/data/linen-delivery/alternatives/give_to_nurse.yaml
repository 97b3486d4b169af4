# A nurse is on the ward: she takes the linen from the robot.
name: give_to_nurse
refines: hand_over_linen
priority: 20
trigger:
  plugin: trigger-nurse-on-ward      # Python, plugins/nurse-on-ward
  params: { room: ward }
  skills: [perceive_people]

roles:
  linen_robot:
    managed: true
  nurse:
    managed: false

root:
  task: hand_to_nurse
  method: m_hand
  order: sequential
  subtasks:
    - task: nurse_takes_linen
      role: nurse
      done_when: linen-taken
