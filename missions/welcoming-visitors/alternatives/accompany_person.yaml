# The person needs help and the entrance manager lets the robot leave its
# post: the robot asks, the manager approves, and the robot guides the person
# to the ward and tells the operator it has arrived.
name: accompany_person
refines: assist_person
priority: 20
trigger:
  plugin: trigger-needs-help-post-free
  params: { object: visitor, post: entrance_post }
  skills: [perceive_humans, query_admin_db]

roles:
  reception_robot:
    managed: true
  entrance_manager:
    managed: false
    description: the professional managing the entrance, who decides whether the robot may leave

root:
  task: accompany_to_destination
  method: m_accompany
  order: sequential
  subtasks:
    - task: request_leave
      role: reception_robot
      skill: send_notification
      params: { object: leave_request }    # to the entrance manager
    - task: manager_approves
      role: entrance_manager
      done_when: leave-approved
    - task: guide_to_ward
      role: reception_robot
      skill: navigate
      params: { place: cardiology_ward }
    - task: report_arrival
      role: reception_robot
      skill: send_notification
      params: { object: arrival_notice }   # to the healthcare operator
