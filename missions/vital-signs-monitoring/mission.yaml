# RoboMAX exemplar "Vital Signs Monitoring" (Askarpour et al., SEAMS 2021;
# Filippone et al., SEAMS 2024, Section 5.2 and Table 2: mission uncertainty
# yes, runtime selection not needed — the clinical record decides).
#
# Every two hours a robot visits an occupied room, checks that the patient is
# available, identifies the patient by barcode, announces the procedure and
# collects the vital signs, then marks the check as done.
#
# Mission uncertainty modelled: WHICH vital signs must be collected depends on
# the inpatient's clinical condition (infectious disease, post-surgical,
# diabetes, ...), and not every condition can be foreseen when the mission is
# written. `collect_vital_signs` is therefore an adaptable task; one
# alternative per known condition lives in alternatives/, and a new condition
# gets a new alternative (hot-deployed) instead of a new mission.
#
# Every skill and trigger is a real plugin (docs/plugins.md, "Plugin
# catalogue"); what they act on in the simulated ward is declared in
# map.yaml (`objects:`, `actions:`), and the scenarios give the clinical
# records (`knowledge:`) the triggers read.
name: vital-signs-monitoring
description: Check an inpatient's vital signs with the measurements their clinical condition requires.

limits:
  time_bound_s: 1800      # a round every two hours; one room must take under 30 minutes
  min_battery_pct: 25     # "if there is not enough battery, the robot should recharge"

roles:
  vitals_robot:
    managed: true
    description: robot with vital-sign sensors that visits the rooms
  patient:
    managed: false
    description: the inpatient, who follows the robot's instructions

root:
  task: vital_signs_round
  method: m_round
  order: sequential
  subtasks:
    - task: navigate_to_room
      role: vitals_robot
      skill: navigate
      params: { place: room_door }
    - task: check_patient_available
      role: vitals_robot
      skill: check_availability
      params: { object: inpatient }   # the ward's record: `inpatient.available`
    - task: identify_patient
      method: m_identify
      order: sequential
      subtasks:
        - task: approach_bed
          role: vitals_robot
          skill: navigate
          params: { place: bed_side }
        - task: scan_patient_barcode
          role: vitals_robot
          skill: scan_barcode
          params: { object: wristband }
    - task: prepare_patient
      method: m_prepare
      order: unordered
      subtasks:
        - task: announce_procedure
          role: vitals_robot
          skill: speak
          params: { message: vital_signs_instructions }
        - task: patient_gets_ready
          role: patient
          done_when: patient-ready
    # Adaptable: the measurements depend on the clinical condition (RoboMAX
    # "mission specification" uncertainty, Section 5.2 of the paper).
    - task: collect_vital_signs
      role: vitals_robot
      adaptable: true
    - task: mark_check_done
      role: vitals_robot
      skill: update_record
      params: { object: vital_signs_chart }
    - task: return_to_station
      role: vitals_robot
      skill: navigate
      params: { place: nurse_station }
