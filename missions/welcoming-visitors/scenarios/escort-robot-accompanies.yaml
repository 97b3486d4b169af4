# The visitor needs help but the entrance post is busy: the post-free trigger
# does not hold, the post-busy one does, so the reception robot calls the
# escort robot, which takes the visitor to the ward.
description: Visitor who needs help, entrance post busy.
seed: 42
people:
  - id: visitor
    kind: visitor
    position: { x: 1.0, y: 0.9 }      # in front of the reception robot
    schedule:
      - { at_s: 10, go_to: { x: 13.0, y: 16.3 } }   # told the way, sets off for the ward
  - id: operator
    kind: healthcare_operator
    position: { x: 14.0, y: 16.0 }    # waits in the cardiology ward
  - id: entrance_manager
    kind: entrance_manager
    position: { x: 0.9, y: -0.8 }     # at the entrance post
objects:
  entrance_post: busy
knowledge:
  visitor.needs_help: "true"
  visitor.destination: cardiology_ward
expect: { assist_person: escort_robot_accompanies }
