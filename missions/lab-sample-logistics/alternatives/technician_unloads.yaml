# A laboratory technician is at the reception desk (in the room
# `laboratory`): the transporter authenticates the technician, opens the
# drawer, and the technician takes the sample out of it.
# The default when no trigger holds: the transporter then waits at the desk
# until a technician comes (skill-authenticate-person waits up to 300 s).
name: technician_unloads
refines: unload_sample
priority: 10
default: true
trigger:
  plugin: trigger-technician-present
  params: { room: laboratory }
  skills: [perceive_humans, query_lab_status]

roles:
  transporter:
    managed: true
  technician:
    managed: false
    description: authorized laboratory personnel

root:
  task: unload_by_technician
  method: m_technician
  order: sequential
  subtasks:
    - task: authenticate_technician
      role: transporter
      skill: authenticate_person
      params: { role: technician }
    - task: open_drawer_for_technician
      role: transporter
      skill: operate_drawer
      params: { object: locked_drawer }
    - task: technician_takes_sample
      role: technician
      done_when: sample-taken
    - task: close_drawer_after_technician
      role: transporter
      skill: operate_drawer
      params: { object: locked_drawer }
