# A mission written from the docs alone, as a user of adaptask would: a
# robot brings fresh linen from the laundry to the ward. Whether a nurse
# takes it there or it goes into the ward's cupboard is decided when the
# robot arrives (`hand_over_linen`). Its two triggers and the skill that
# stows the linen are the mission's own plugins (`plugins/`), scaffolded
# by the test (host/cli/tests/own_mission.rs).
name: linen-delivery
description: Bring fresh linen from the laundry to the ward.

limits:
  time_bound_s: 900

roles:
  linen_robot:
    managed: true
    description: carries the linen
  laundry_staff:
    managed: false
    description: loads the linen onto the robot

root:
  task: deliver_linen
  method: m_deliver
  order: sequential
  subtasks:
    - task: go_to_laundry
      role: linen_robot
      skill: navigate
      params: { place: laundry }
    - task: load_linen
      role: laundry_staff
      done_when: linen-loaded
    - task: go_to_ward
      role: linen_robot
      skill: navigate
      params: { place: ward_entry }
    - task: hand_over_linen
      role: linen_robot
      adaptable: true
    - task: go_home
      role: linen_robot
      skill: navigate
      params: { place: dock }
