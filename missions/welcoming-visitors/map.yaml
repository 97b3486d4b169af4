# Hospital entrance hall, the main corridor, the corridor to the cardiology
# ward and the ward (world frame, metres).
places:
  entrance:         { x: 0.0,  y: 0.0 }    # the reception robot's post
  information_desk: { x: 3.0,  y: 2.0 }
  escort_dock:      { x: -4.0, y: 2.0 }
  main_corridor:    { x: 12.0, y: 0.0 }
  cardiology_ward:  { x: 12.0, y: 13.5 }   # inside the ward, past its door

routes:
  - [entrance, information_desk]
  - [entrance, escort_dock]
  - [entrance, main_corridor]
  - [main_corridor, cardiology_ward]

# The world's observable events (reported by the simulated people); a
# human task's `done_when` names one.
events: [leave-approved, person-received]

# What the robots and the people act on (docs/mission-format.md, "objects
# and actions"). The entrance post's state (free / busy) is what the
# entrance manager decides and the reception robot perceives; the visitor
# carries a badge, which the healthcare operator in the ward receives.
objects:
  entrance_post:  { state: free, holder: entrance, states: [busy, unstaffed] }   # a scenario sets busy / unstaffed
  leave_request:  { state: not-asked, holder: entrance }
  arrival_notice: { state: not-sent, holder: cardiology_ward }
  visitor_badge:  { state: issued, holder: visitor }
  screen:         { state: idle, per_robot: true }   # each robot's display

actions:
  # show_the_way: the route on the robot's screen
  - { name: display, object: screen, by: robot, from: [], to: showing-route, duration_s: 15 }
  # accompany_person: the robot asks the entrance manager to leave its post;
  # the manager at the post approves while the post is free
  # (manager_approves, done_when: leave-approved)
  - { name: notify, object: leave_request, by: robot, from: [not-asked], to: asked, duration_s: 1 }
  - name: approve
    object: leave_request
    by: entrance_manager
    from: [asked]
    to: approved
    near: holder
    requires: { entrance_post: free }
    duration_s: 5
    event: leave-approved
  # every alternative tells the ward's operator that the person is coming
  - { name: notify, object: arrival_notice, by: robot, from: [not-sent], to: sent, duration_s: 1 }
  # operator_receives_person (done_when: person-received): the operator,
  # told the person is coming, receives them once they stand beside her
  - name: receive
    object: visitor_badge
    by: healthcare_operator
    from: [issued]
    to: received
    near: holder
    requires: { arrival_notice: sent }
    duration_s: 3
    event: person-received

# Geometry of the simulated hospital (owned by the simulation; see
# docs/scenario-format.md). The entrance hall opens east into the main
# corridor (a 1.6 m door at x 6); from the corridor's east part a 3 m wide
# corridor runs north to the cardiology ward, which it enters at y 12.
rooms:
  entrance_hall:   { min: [-6.0, -3.0], max: [6.0, 4.0] }
  main_corridor:   { min: [6.0, -1.5],  max: [14.0, 1.5] }
  ward_corridor:   { min: [10.5, 1.5],  max: [13.5, 12.0] }
  cardiology_ward: { min: [8.0, 12.0],  max: [17.0, 19.0] }

walls:
  # entrance hall (door to the main corridor y -0.8..0.8)
  - { from: [-6.0, -3.0], to: [6.0, -3.0] }
  - { from: [-6.0, 4.0], to: [6.0, 4.0] }
  - { from: [-6.0, -3.0], to: [-6.0, 4.0] }
  - { from: [6.0, -3.0], to: [6.0, -0.8] }
  - { from: [6.0, 0.8], to: [6.0, 4.0] }
  # main corridor (it opens north into the ward corridor between x 10.5 and 13.5)
  - { from: [6.0, -1.5], to: [14.0, -1.5] }
  - { from: [14.0, -1.5], to: [14.0, 1.5] }
  - { from: [6.0, 1.5], to: [10.5, 1.5] }
  - { from: [13.5, 1.5], to: [14.0, 1.5] }
  # ward corridor
  - { from: [10.5, 1.5], to: [10.5, 12.0] }
  - { from: [13.5, 1.5], to: [13.5, 12.0] }
  # cardiology ward (the ward corridor opens into it between x 10.5 and 13.5)
  - { from: [8.0, 12.0], to: [10.5, 12.0] }
  - { from: [13.5, 12.0], to: [17.0, 12.0] }
  - { from: [8.0, 12.0], to: [8.0, 19.0] }
  - { from: [8.0, 19.0], to: [17.0, 19.0] }
  - { from: [17.0, 12.0], to: [17.0, 19.0] }
