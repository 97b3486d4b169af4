# RoboMAX exemplar "Welcoming people to the hospital" (Askarpour et al.,
# SEAMS 2021; Filippone et al., SEAMS 2024, Section 5.2 and Table 2: mission
# uncertainty yes, runtime selection needed).
#
# A reception robot at the entrance identifies a visitor or patient, looks up
# in the hospital's administrative database where they should go, tells
# them, and helps them get there; the healthcare operator waiting for the
# person is told where they are.
#
# Mission uncertainty modelled: "the mission changes when the robot has to
# accompany the person". How the person is helped depends on their
# assistance level, on whether the entrance manager lets the robot leave its
# post, and on whether another escort is available: `assist_person` is an
# adaptable task. The alternative `escort_robot_accompanies` brings a role
# the main mission does not have.
#
# Every skill and trigger is a real plugin (docs/plugins.md, "Plugin
# catalogue"); what they act on in the simulated hospital is declared in
# map.yaml (`objects:`, `actions:`). The administrative database is the
# scenario's `knowledge:` (`visitor.needs_help`, `visitor.destination`);
# whether the robot may leave its post is the `entrance_post` object's state.
name: welcoming-visitors
description: Welcome a person at the hospital entrance and help them reach their destination.

limits:
  time_bound_s: 1800
  min_battery_pct: 30     # the reception robot must stay on duty afterwards

roles:
  reception_robot:
    managed: true
    description: robot posted at the entrance, connected to the administrative database
  healthcare_operator:
    managed: false
    description: the operator in the ward who waits for the person

root:
  task: welcome_person
  method: m_welcome
  order: sequential
  subtasks:
    - task: go_to_post
      role: reception_robot
      skill: navigate
      params: { place: entrance }
    - task: identify_person
      role: reception_robot
      skill: recognize_face
      params: { object: visitor }
    - task: find_destination
      role: reception_robot
      skill: query_admin_db
      params: { object: visitor }
    - task: tell_destination
      role: reception_robot
      skill: speak
      params: { message: destination_directions }
    # Adaptable: how the person is helped to the destination (RoboMAX
    # "mission specification" uncertainty, Section 5.2 of the paper).
    - task: assist_person
      role: reception_robot
      adaptable: true
    # The robot's part ends once the operator has received the person
    # (person-received); then it goes back to its post.
    - task: arrival
      method: m_arrival
      order: sequential
      subtasks:
        - task: operator_receives_person
          role: healthcare_operator
          done_when: person-received
        - task: back_to_post
          role: reception_robot
          skill: navigate
          params: { place: entrance }
