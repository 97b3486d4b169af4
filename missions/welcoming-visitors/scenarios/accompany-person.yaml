# The visitor needs help (admin database) and the entrance post is free: the
# needs-help-post-free trigger holds, so the reception robot asks the entrance
# manager, who approves, and takes the visitor to the ward.
description: Visitor who needs help, entrance post free, manager at the post.
seed: 41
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
  visitor.needs_help: "true"
  visitor.destination: cardiology_ward
expect: { assist_person: accompany_person }
