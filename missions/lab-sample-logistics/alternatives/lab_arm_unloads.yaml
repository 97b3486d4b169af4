# The lab's robotic arm is free: the transporter docks at the arm, opens the
# drawer, and the arm picks the sample, scans its barcode and loads it into
# the analysis machine's entry module.
name: lab_arm_unloads
refines: unload_sample
priority: 20
trigger:
  plugin: trigger-lab-arm-available
  params: { object: lab_status, state: arm-free }
  skills: [query_lab_status]

roles:
  transporter:
    managed: true
  lab_arm:
    managed: true
    description: fixed robotic arm that sorts samples into the analysis machines

root:
  task: unload_with_arm
  method: m_arm
  order: sequential
  subtasks:
    - task: dock_at_arm
      role: transporter
      skill: navigate
      params: { place: arm_station }
    - task: open_drawer_for_arm
      role: transporter
      skill: operate_drawer
      params: { object: locked_drawer }
    - task: arm_picks_sample
      role: lab_arm
      skill: pick_sample
      params: { object: sample }
    - task: after_pick
      method: m_after_pick
      order: unordered
      subtasks:
        - task: close_drawer_after_arm
          role: transporter
          skill: operate_drawer
          params: { object: locked_drawer }
        - task: sort_sample
          method: m_sort
          order: sequential
          subtasks:
            - task: scan_sample_barcode
              role: lab_arm
              skill: scan_barcode
              params: { object: sample }
            - task: load_analyzer
              role: lab_arm
              skill: load_analyzer
              params: { object: sample }
