# The visitor can walk alone (needs_help is false): neither needs-help trigger
# holds, the person-autonomous one does, so the robot shows the route on its
# screen and tells the operator.
description: Autonomous visitor, entrance post free.
seed: 43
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
  entrance_post: free
knowledge:
  visitor.needs_help: "false"
  visitor.destination: cardiology_ward
expect: { assist_person: show_the_way }
