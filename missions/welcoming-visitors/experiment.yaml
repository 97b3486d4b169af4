# The experiment of welcoming visitors (docs/experiment.md,
# "experiment.yaml"): how the reception robot helps a visitor to the ward,
# against the administrative database and the entrance post when it decides.

decisions:
  - task: assist_person
    rules:
      # The visitor needs help and the entrance manager lets the robot go.
      - when: { needs_help: "true", post: free }
        expect: accompany_person              # priority 20
      # The visitor needs help and the post is busy: an escort robot.
      - when: { needs_help: "true", post: busy }
        expect: escort_robot_accompanies      # priority 15
      # The visitor can walk alone (its trigger), or nobody manages the
      # post (the default): the robot shows the way.
      - expect: show_the_way

observe:
  needs_help: { fact: visitor.needs_help }
  post: { object: entrance_post }
  manager: { anyone_in: entrance_hall, kinds: [entrance_manager], yes: present, no: absent }

description: "visitor needs help {needs_help}, entrance post {post}"

areas:
  # In front of the reception robot at `entrance`.
  in_front: { min: [0.8, 0.7], max: [1.3, 1.2] }
  # At the entrance post.
  at_the_post: { min: [0.8, -1.1], max: [1.2, -0.7] }
  # Waiting in the cardiology ward.
  in_the_ward: { min: [13.8, 15.8], max: [14.4, 16.4] }

people:
  # Told the way, the visitor sets off for the ward 90-120 s into the run,
  # after the robot (anywhere in the hall at first) has recognised them,
  # looked them up and told them.
  - id: visitor
    kind: visitor
    at: { area: in_front }
    moves_at_s: [90, 120]
    walks_to: { x: 13.0, y: 16.3 }
  - id: operator
    kind: healthcare_operator
    at: { area: in_the_ward }

knowledge:
  visitor.destination: cardiology_ward
  visitor.needs_help: { "true": 2, "false": 1, ~: 1 }   # `~`: not in the database

factors:
  # The entrance post: free or busy with its manager there, or unstaffed.
  - name: post
    levels:
      - weight: 2
        objects: { entrance_post: free }
        people:
          - { id: entrance_manager, kind: entrance_manager, at: { area: at_the_post } }
      - weight: 1
        objects: { entrance_post: busy }
        people:
          - { id: entrance_manager, kind: entrance_manager, at: { area: at_the_post } }
      - weight: 1
        objects: { entrance_post: unstaffed }

robots:
  greeter1: { rooms: [entrance_hall] }
  guide1: { rooms: [entrance_hall, main_corridor] }   # the escort robot
  guide2: fixed                                       # below the battery minimum, docked
