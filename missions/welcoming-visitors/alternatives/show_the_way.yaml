# The person can walk there alone: the robot shows the route on its screen
# and tells the operator that the person is on the way. The default.
name: show_the_way
refines: assist_person
priority: 10
default: true
trigger:
  plugin: trigger-person-autonomous
  params: { object: visitor }
  skills: [perceive_humans, query_admin_db]

roles:
  reception_robot:
    managed: true

root:
  task: give_directions
  method: m_directions
  order: unordered
  subtasks:
    - task: display_route
      role: reception_robot
      skill: display_route
      params: { object: screen, place: cardiology_ward }
    - task: notify_operator
      role: reception_robot
      skill: send_notification
      params: { object: arrival_notice }   # to the healthcare operator
