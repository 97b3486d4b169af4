# RoboMAX exemplar "Lab Samples Logistics" (Askarpour et al., SEAMS 2021;
# Filippone et al., SEAMS 2024, Section 5.2 and Table 2: mission uncertainty
# yes, runtime selection needed). The main mission follows MissionControl's
# lab-samples iHTN (host/mission/tests/data/missioncontrol/ihtn_lsl.json).
#
# A nurse on a patient floor puts a barcoded sample into the transporter
# robot's locked drawer; the robot carries it to the laboratory, where it is
# unloaded, and the pickup and delivery times are logged.
#
# Mission uncertainty modelled: the tasks that unload the sample in the lab
# depend on who picks it up — the lab's robotic arm or a technician — and on
# who is present; an assistant robot may be introduced in the lab later.
# `unload_sample` is therefore an adaptable task. The alternative
# `assistant_robot_unloads` brings a role the main mission does not have.
#
# The world (map.yaml) holds the sample, every robot's locked drawer and the
# lab's status board, and the actions on them: the robots' skills open and
# close drawers, pick, scan and load the sample; the nurse deposits it and a
# technician takes it by themselves. See scenarios/ for one run per
# alternative.
name: lab-sample-logistics
description: Carry a lab sample from a patient floor to the laboratory in a locked drawer.

limits:
  time_bound_s: 1800      # laboratory protocols bound the collection-to-delivery time
  min_battery_pct: 20

roles:
  transporter:
    managed: true
    description: mobile robot with secure locked drawers
  nurse:
    managed: false
    description: the nurse who collected the sample on the patient floor

root:
  task: sample_delivery
  method: m_delivery
  order: sequential
  subtasks:
    - task: approach_nurse
      method: m_approach_nurse
      order: sequential
      subtasks:
        - task: navigate_to_ward
          role: transporter
          skill: navigate
          params: { place: pc_room_2 }
        - task: authenticate_nurse
          role: transporter
          skill: authenticate_person
          params: { role: nurse }
    - task: pick_sample
      method: m_pick_sample
      order: sequential
      subtasks:
        - task: open_drawer_for_nurse
          role: transporter
          skill: operate_drawer
          params: { object: locked_drawer }
        - task: deposit_sample
          role: nurse
          done_when: sample-deposited
        - task: close_drawer_after_deposit
          role: transporter
          skill: operate_drawer
          params: { object: locked_drawer }
    - task: log_pickup
      role: transporter
      skill: log_event
      params: { object: sample, place: pc_room_2 }
    - task: navigate_to_lab
      role: transporter
      skill: navigate
      params: { place: laboratory }
    # Adaptable: who unloads the sample in the lab (RoboMAX "mission
    # specification" uncertainty — personnel behaviour, Section 5.2).
    - task: unload_sample
      role: transporter
      adaptable: true
    - task: log_delivery
      role: transporter
      skill: log_event
      params: { object: sample, place: laboratory }
    - task: return_to_dock
      role: transporter
      skill: navigate
      params: { place: transporter_dock }
