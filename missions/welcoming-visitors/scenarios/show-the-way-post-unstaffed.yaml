# The visitor needs help, but nobody manages the entrance post (its state is
# neither free nor busy): no trigger holds, and the default, showing the way,
# applies.
description: Visitor who needs help, entrance post unstaffed.
seed: 44
people:
  - id: visitor
    kind: visitor
    position: { x: 1.0, y: 0.9 }      # in front of the reception robot
    schedule:
      - { at_s: 10, go_to: { x: 13.0, y: 16.3 } }   # told the way, sets off for the ward
  - id: operator
    kind: healthcare_operator
    position: { x: 14.0, y: 16.0 }    # waits in the cardiology ward
objects:
  entrance_post: unstaffed
knowledge:
  visitor.needs_help: "true"
  visitor.destination: cardiology_ward
expect: { assist_person: show_the_way }
