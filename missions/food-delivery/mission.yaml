# The paper's running example (Filippone et al., SEAMS 2024, Figure 2):
# a carrier robot fetches a meal from the kitchen and brings it to an
# inpatient's room. How the meal is handed over cannot be specified in
# advance, so `deliver_meal` is an adaptable task; see alternatives/.
name: food-delivery
description: Deliver a meal from the hospital kitchen to an inpatient.

limits:
  time_bound_s: 1800      # the whole mission must fit in 30 minutes
  min_battery_pct: 20     # no robot may end the mission below 20 % battery

# A coalition robot silent for 5 s (its process died, its link is cut) is
# lost: its role goes to a robot outside the coalition, from the first step
# it had not confirmed done. If it comes back, the replacement keeps the role.
on_robot_loss: { lost_after_s: 5, replace: true, reconcile: keep-replacement }

roles:
  carrier:
    managed: true
    description: robot with a tray that brings the meal
  kitchen_assistant:
    managed: false
    description: kitchen staff member who puts the meal on the tray

root:
  task: meal_delivery
  method: m_delivery
  order: sequential
  subtasks:
    - task: take_meal
      method: m_take
      order: sequential
      subtasks:
        - task: navigate_to_kitchen
          role: carrier
          skill: navigate
          params: { place: kitchen }
        - task: load_meal
          method: m_load
          order: unordered
          subtasks:
            - task: place_on_tray
              role: kitchen_assistant
              done_when: meal-loaded   # the world event that says the meal is on the tray
            - task: wait_load
              role: carrier
              skill: wait_tray_loaded
              params: { object: meal }
    - task: navigate_to_room
      role: carrier
      skill: navigate
      params: { place: patient_room_door }
    - task: deliver_meal
      role: carrier
      adaptable: true
    - task: return_home
      role: carrier
      skill: navigate
      params: { place: home }
