# RoboMAX exemplar "Day Life in Nursing Homes" (Askarpour et al., SEAMS 2021;
# Filippone et al., SEAMS 2024, Section 5.2 and Table 2: mission uncertainty
# yes, runtime selection not needed — the resident's record decides).
#
# During free time a care robot visits a resident in the common room, checks
# on their health, dispenses the medication with a glass of water, records
# the activity, and a caregiver later reviews whether the pills were taken.
#
# Mission uncertainty modelled (two adaptable tasks, as the paper notes this
# exemplar has the uncertainties of both Vital Signs Monitoring and Medicine
# Logistics):
# - `health_check`: the check-up changes with the resident's needs (basic
#   requests, riddles or pictures to test baseline capabilities,
#   questionnaires on heart failure or diabetes, alerting the nurse).
# - `dispense_medication`: how the pills are given depends on whether the
#   resident is independent.
#
# Every skill and trigger is a real plugin (docs/plugins.md, "Plugin
# catalogue"); what they act on in the simulated home is declared in
# map.yaml (`objects:`, `actions:`), and the scenarios give the residents'
# records (`knowledge:`, `mobility:`) the triggers read.
name: nursing-home-day
description: A care robot's free-time visit to a nursing-home resident, with check-up and medication.

limits:
  time_bound_s: 2400
  min_battery_pct: 20

roles:
  care_robot:
    managed: true
    description: social service robot with a pill dispenser and a water jug
  caregiver:
    managed: false
    description: caregiver who reviews the recorded activity

root:
  task: resident_visit
  method: m_visit
  order: sequential
  subtasks:
    - task: navigate_to_common_room
      role: care_robot
      skill: navigate
      params: { place: common_room }
    - task: greet_resident
      role: care_robot
      skill: speak
      params: { message: greeting }
    # Adaptable: the kind of check-up (RoboMAX "mission specification"
    # uncertainty — the needs of the residents, Section 5.2).
    - task: health_check
      role: care_robot
      adaptable: true
    # Adaptable: how the medication is dispensed (the Medicine Logistics
    # uncertainty in this exemplar).
    - task: dispense_medication
      role: care_robot
      adaptable: true
    - task: record_activity
      role: care_robot
      skill: record_activity
      params: { object: medication_log }
    - task: wrap_up
      method: m_wrap_up
      order: unordered
      subtasks:
        - task: caregiver_reviews_log
          role: caregiver
          done_when: log-reviewed
        - task: return_to_dock
          role: care_robot
          skill: navigate
          params: { place: robot_dock }
