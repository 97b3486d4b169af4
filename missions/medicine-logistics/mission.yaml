# RoboMAX exemplar "Medicine Logistics" (Askarpour et al., SEAMS 2021;
# Filippone et al., SEAMS 2024, Section 5.2 and Table 2: mission uncertainty
# yes, runtime selection needed).
#
# A robotic arm in the pharmacy storage room loads the medicines into the
# courier robot's locked drawers; the courier drives to the patient room,
# where the medicine is dispensed, and returns to the pharmacy.
#
# Mission uncertainty modelled: HOW the medicine is dispensed depends on the
# agent in charge (a nurse or a robot), the medicine and the patient's
# condition, and unforeseen circumstances (e.g. the patient refuses the pills)
# keep appearing. `dispense_medicine` is therefore an adaptable task; the
# alternatives in alternatives/ are the dispensing interactions known today.
# One of them (`assisted_dispensing`) brings a role that the main mission
# does not have: a dispensing assistant robot.
#
# The world (map.yaml) holds the prescription and every robot's locked
# drawer, and the actions on them: the robots' skills pick and place the
# medicine, open and close drawers and dispense the pills; a nurse takes the
# medicine out of a drawer and the patient takes the pills by themselves.
# See scenarios/ for one run per alternative.
name: medicine-logistics
description: Bring time-sensitive medicines from the pharmacy to an inpatient and have them dispensed.

limits:
  time_bound_s: 1200      # "some medicines are very time sensitive"
  min_battery_pct: 20

roles:
  courier:
    managed: true
    description: mobile robot with secure locked drawers
  storage_arm:
    managed: true
    description: fixed robotic arm in the pharmacy storage room

root:
  task: medicine_delivery
  method: m_delivery
  order: sequential
  subtasks:
    - task: navigate_to_pharmacy
      role: courier
      skill: navigate
      params: { place: pharmacy }
    - task: load_medicines
      method: m_load
      order: unordered
      subtasks:
        - task: pick_and_load
          method: m_pick_and_load
          order: sequential
          subtasks:
            - task: pick_medicine
              role: storage_arm
              skill: pick_medicine
              params: { object: prescription, place: pharmacy }
            - task: put_in_drawer
              role: storage_arm
              skill: place_in_drawer
              params: { object: prescription, place: pharmacy }
        - task: wait_drawer_loaded
          role: courier
          skill: wait_drawer_loaded
          params: { object: prescription }
    - task: lock_drawer
      role: courier
      skill: operate_drawer
      params: { object: locked_drawer }
    - task: navigate_to_room
      role: courier
      skill: navigate
      params: { place: patient_room }
    # Adaptable: who dispenses and how (RoboMAX "mission specification"
    # uncertainty — unexpected patient behaviour, Section 5.2 of the paper).
    - task: dispense_medicine
      role: courier
      adaptable: true
    - task: log_delivery
      role: courier
      skill: log_event
      params: { object: prescription }
    - task: return_to_pharmacy
      role: courier
      skill: navigate
      params: { place: pharmacy }
