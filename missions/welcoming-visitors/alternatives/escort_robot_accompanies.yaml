# The person needs help but the reception robot cannot leave its post: it
# calls an escort robot (a role the main mission does not have), which comes
# to the entrance and guides the person, while the reception robot tells the
# operator.
name: escort_robot_accompanies
refines: assist_person
priority: 15
trigger:
  plugin: trigger-needs-help-post-busy
  params: { object: visitor, post: entrance_post }
  skills: [perceive_humans, query_admin_db]

roles:
  reception_robot:
    managed: true
  escort_robot:
    managed: true
    description: mobile robot that guides people through the hospital

root:
  task: escort_by_robot
  method: m_escort
  order: sequential
  subtasks:
    - task: call_escort
      role: reception_robot
      skill: call_robot
      params: { role: escort_robot }
    - task: escort_to_entrance
      role: escort_robot
      skill: navigate
      params: { place: entrance }
    - task: guide_and_notify
      method: m_guide
      order: unordered
      subtasks:
        - task: escort_guides_person
          role: escort_robot
          skill: navigate
          params: { place: cardiology_ward }
        - task: tell_operator
          role: reception_robot
          skill: send_notification
          params: { object: arrival_notice }   # to the healthcare operator
    - task: escort_back_to_dock
      role: escort_robot
      skill: navigate
      params: { place: escort_dock }
