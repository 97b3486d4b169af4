# Neither the arm nor a technician is free, and the lab has an assistant
# robot (Section 5.2: "if, e.g., an assistant robot is introduced in the
# lab"): the transporter calls it; it takes the sample and carries it to the
# arm's input tray, so the transporter can leave at once: once it has closed
# the drawer it goes on with its mission without waiting for the assistant
# (`leaves_early`; by default the adaptable task's robot waits at the end of
# an alternative until every robot of it is done).
name: assistant_robot_unloads
refines: unload_sample
priority: 5
trigger:
  plugin: trigger-lab-busy-assistant-free
  params: { object: lab_status, state: busy-assistant-free }
  skills: [perceive_humans, query_lab_status]
leaves_early: [transporter]

roles:
  transporter:
    managed: true
  lab_assistant:
    managed: true
    description: mobile lab robot with a gripper

root:
  task: unload_by_assistant
  method: m_assistant
  order: sequential
  subtasks:
    - task: call_lab_assistant
      role: transporter
      skill: call_robot
      params: { role: lab_assistant }
    - task: assistant_to_reception
      role: lab_assistant
      skill: navigate
      params: { place: lab_handover }
    - task: open_drawer_for_assistant
      role: transporter
      skill: operate_drawer
      params: { object: locked_drawer }
    - task: assistant_picks_sample
      role: lab_assistant
      skill: pick_sample
      params: { object: sample }
    - task: hand_off
      method: m_hand_off
      order: unordered
      subtasks:
        - task: close_drawer_after_assistant
          role: transporter
          skill: operate_drawer
          params: { object: locked_drawer }
        - task: assistant_to_arm_tray
          role: lab_assistant
          skill: navigate
          params: { place: arm_station }
