# Nobody takes it: the store robot opens the ward's cupboard and the linen
# robot stows the linen there. The default.
name: stow_in_cupboard
refines: hand_over_linen
priority: 10
default: true
trigger:
  plugin: trigger-cupboard-free      # Rust, plugins/cupboard-free
  params: { object: cupboard, state: free }
  skills: [perceive_people]

roles:
  linen_robot:
    managed: true
  store_robot:
    managed: true

root:
  task: stow
  method: m_stow
  order: sequential
  subtasks:
    - task: go_to_cupboard
      role: store_robot
      skill: navigate
      params: { place: cupboard_side }
    - task: open_cupboard
      role: store_robot
      skill: open_cupboard
      params: { action: open, object: cupboard }
    - task: drive_to_cupboard
      role: linen_robot
      skill: navigate
      params: { place: cupboard_front }
    - task: stow_linen
      role: linen_robot
      skill: stow_linen
      params: { action: stow, object: linen }
