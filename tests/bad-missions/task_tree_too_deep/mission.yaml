# Broken on purpose: `navigate_to_kitchen` sits under 62 one-task methods
# (go_1 ... go_62), at level 65 of the tree, one beyond the limit of 64.
#
# The paper's running example (Filippone et al., SEAMS 2024, Figure 2):
# a carrier robot fetches a meal from the kitchen and brings it to an
# inpatient's room. How the meal is handed over cannot be specified in
# advance, so `deliver_meal` is an adaptable task; see alternatives/.
name: food-delivery
description: Deliver a meal from the hospital kitchen to an inpatient.

limits:
  time_bound_s: 1800      # the whole mission must fit in 30 minutes
  min_battery_pct: 20     # no robot may end the mission below 20 % battery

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
        - task: go_1
          method: m_go_1
          order: sequential
          subtasks:
            - task: go_2
              method: m_go_2
              order: sequential
              subtasks:
                - task: go_3
                  method: m_go_3
                  order: sequential
                  subtasks:
                    - task: go_4
                      method: m_go_4
                      order: sequential
                      subtasks:
                        - task: go_5
                          method: m_go_5
                          order: sequential
                          subtasks:
                            - task: go_6
                              method: m_go_6
                              order: sequential
                              subtasks:
                                - task: go_7
                                  method: m_go_7
                                  order: sequential
                                  subtasks:
                                    - task: go_8
                                      method: m_go_8
                                      order: sequential
                                      subtasks:
                                        - task: go_9
                                          method: m_go_9
                                          order: sequential
                                          subtasks:
                                            - task: go_10
                                              method: m_go_10
                                              order: sequential
                                              subtasks:
                                                - task: go_11
                                                  method: m_go_11
                                                  order: sequential
                                                  subtasks:
                                                    - task: go_12
                                                      method: m_go_12
                                                      order: sequential
                                                      subtasks:
                                                        - task: go_13
                                                          method: m_go_13
                                                          order: sequential
                                                          subtasks:
                                                            - task: go_14
                                                              method: m_go_14
                                                              order: sequential
                                                              subtasks:
                                                                - task: go_15
                                                                  method: m_go_15
                                                                  order: sequential
                                                                  subtasks:
                                                                    - task: go_16
                                                                      method: m_go_16
                                                                      order: sequential
                                                                      subtasks:
                                                                        - task: go_17
                                                                          method: m_go_17
                                                                          order: sequential
                                                                          subtasks:
                                                                            - task: go_18
                                                                              method: m_go_18
                                                                              order: sequential
                                                                              subtasks:
                                                                                - task: go_19
                                                                                  method: m_go_19
                                                                                  order: sequential
                                                                                  subtasks:
                                                                                    - task: go_20
                                                                                      method: m_go_20
                                                                                      order: sequential
                                                                                      subtasks:
                                                                                        - task: go_21
                                                                                          method: m_go_21
                                                                                          order: sequential
                                                                                          subtasks:
                                                                                            - task: go_22
                                                                                              method: m_go_22
                                                                                              order: sequential
                                                                                              subtasks:
                                                                                                - task: go_23
                                                                                                  method: m_go_23
                                                                                                  order: sequential
                                                                                                  subtasks:
                                                                                                    - task: go_24
                                                                                                      method: m_go_24
                                                                                                      order: sequential
                                                                                                      subtasks:
                                                                                                        - task: go_25
                                                                                                          method: m_go_25
                                                                                                          order: sequential
                                                                                                          subtasks:
                                                                                                            - task: go_26
                                                                                                              method: m_go_26
                                                                                                              order: sequential
                                                                                                              subtasks:
                                                                                                                - task: go_27
                                                                                                                  method: m_go_27
                                                                                                                  order: sequential
                                                                                                                  subtasks:
                                                                                                                    - task: go_28
                                                                                                                      method: m_go_28
                                                                                                                      order: sequential
                                                                                                                      subtasks:
                                                                                                                        - task: go_29
                                                                                                                          method: m_go_29
                                                                                                                          order: sequential
                                                                                                                          subtasks:
                                                                                                                            - task: go_30
                                                                                                                              method: m_go_30
                                                                                                                              order: sequential
                                                                                                                              subtasks:
                                                                                                                                - task: go_31
                                                                                                                                  method: m_go_31
                                                                                                                                  order: sequential
                                                                                                                                  subtasks:
                                                                                                                                    - task: go_32
                                                                                                                                      method: m_go_32
                                                                                                                                      order: sequential
                                                                                                                                      subtasks:
                                                                                                                                        - task: go_33
                                                                                                                                          method: m_go_33
                                                                                                                                          order: sequential
                                                                                                                                          subtasks:
                                                                                                                                            - task: go_34
                                                                                                                                              method: m_go_34
                                                                                                                                              order: sequential
                                                                                                                                              subtasks:
                                                                                                                                                - task: go_35
                                                                                                                                                  method: m_go_35
                                                                                                                                                  order: sequential
                                                                                                                                                  subtasks:
                                                                                                                                                    - task: go_36
                                                                                                                                                      method: m_go_36
                                                                                                                                                      order: sequential
                                                                                                                                                      subtasks:
                                                                                                                                                        - task: go_37
                                                                                                                                                          method: m_go_37
                                                                                                                                                          order: sequential
                                                                                                                                                          subtasks:
                                                                                                                                                            - task: go_38
                                                                                                                                                              method: m_go_38
                                                                                                                                                              order: sequential
                                                                                                                                                              subtasks:
                                                                                                                                                                - task: go_39
                                                                                                                                                                  method: m_go_39
                                                                                                                                                                  order: sequential
                                                                                                                                                                  subtasks:
                                                                                                                                                                    - task: go_40
                                                                                                                                                                      method: m_go_40
                                                                                                                                                                      order: sequential
                                                                                                                                                                      subtasks:
                                                                                                                                                                        - task: go_41
                                                                                                                                                                          method: m_go_41
                                                                                                                                                                          order: sequential
                                                                                                                                                                          subtasks:
                                                                                                                                                                            - task: go_42
                                                                                                                                                                              method: m_go_42
                                                                                                                                                                              order: sequential
                                                                                                                                                                              subtasks:
                                                                                                                                                                                - task: go_43
                                                                                                                                                                                  method: m_go_43
                                                                                                                                                                                  order: sequential
                                                                                                                                                                                  subtasks:
                                                                                                                                                                                    - task: go_44
                                                                                                                                                                                      method: m_go_44
                                                                                                                                                                                      order: sequential
                                                                                                                                                                                      subtasks:
                                                                                                                                                                                        - task: go_45
                                                                                                                                                                                          method: m_go_45
                                                                                                                                                                                          order: sequential
                                                                                                                                                                                          subtasks:
                                                                                                                                                                                            - task: go_46
                                                                                                                                                                                              method: m_go_46
                                                                                                                                                                                              order: sequential
                                                                                                                                                                                              subtasks:
                                                                                                                                                                                                - task: go_47
                                                                                                                                                                                                  method: m_go_47
                                                                                                                                                                                                  order: sequential
                                                                                                                                                                                                  subtasks:
                                                                                                                                                                                                    - task: go_48
                                                                                                                                                                                                      method: m_go_48
                                                                                                                                                                                                      order: sequential
                                                                                                                                                                                                      subtasks:
                                                                                                                                                                                                        - task: go_49
                                                                                                                                                                                                          method: m_go_49
                                                                                                                                                                                                          order: sequential
                                                                                                                                                                                                          subtasks:
                                                                                                                                                                                                            - task: go_50
                                                                                                                                                                                                              method: m_go_50
                                                                                                                                                                                                              order: sequential
                                                                                                                                                                                                              subtasks:
                                                                                                                                                                                                                - task: go_51
                                                                                                                                                                                                                  method: m_go_51
                                                                                                                                                                                                                  order: sequential
                                                                                                                                                                                                                  subtasks:
                                                                                                                                                                                                                    - task: go_52
                                                                                                                                                                                                                      method: m_go_52
                                                                                                                                                                                                                      order: sequential
                                                                                                                                                                                                                      subtasks:
                                                                                                                                                                                                                        - task: go_53
                                                                                                                                                                                                                          method: m_go_53
                                                                                                                                                                                                                          order: sequential
                                                                                                                                                                                                                          subtasks:
                                                                                                                                                                                                                            - task: go_54
                                                                                                                                                                                                                              method: m_go_54
                                                                                                                                                                                                                              order: sequential
                                                                                                                                                                                                                              subtasks:
                                                                                                                                                                                                                                - task: go_55
                                                                                                                                                                                                                                  method: m_go_55
                                                                                                                                                                                                                                  order: sequential
                                                                                                                                                                                                                                  subtasks:
                                                                                                                                                                                                                                    - task: go_56
                                                                                                                                                                                                                                      method: m_go_56
                                                                                                                                                                                                                                      order: sequential
                                                                                                                                                                                                                                      subtasks:
                                                                                                                                                                                                                                        - task: go_57
                                                                                                                                                                                                                                          method: m_go_57
                                                                                                                                                                                                                                          order: sequential
                                                                                                                                                                                                                                          subtasks:
                                                                                                                                                                                                                                            - task: go_58
                                                                                                                                                                                                                                              method: m_go_58
                                                                                                                                                                                                                                              order: sequential
                                                                                                                                                                                                                                              subtasks:
                                                                                                                                                                                                                                                - task: go_59
                                                                                                                                                                                                                                                  method: m_go_59
                                                                                                                                                                                                                                                  order: sequential
                                                                                                                                                                                                                                                  subtasks:
                                                                                                                                                                                                                                                    - task: go_60
                                                                                                                                                                                                                                                      method: m_go_60
                                                                                                                                                                                                                                                      order: sequential
                                                                                                                                                                                                                                                      subtasks:
                                                                                                                                                                                                                                                        - task: go_61
                                                                                                                                                                                                                                                          method: m_go_61
                                                                                                                                                                                                                                                          order: sequential
                                                                                                                                                                                                                                                          subtasks:
                                                                                                                                                                                                                                                            - task: go_62
                                                                                                                                                                                                                                                              method: m_go_62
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
