# What the person can ask SAM, in the person's words. Each request has phrases, made of words and
# {slot}s, and the goal it means: a PDDL formula of domain.pddl over the slots. A slot names an
# object of a PDDL type by its name or by its label (world.yaml's `label`), with or without "the";
# {person} is the waypoint from which the robot serves the person (world.yaml's person).
# Format: docs/robot-package.md. `midas robot examples examples/sam` prints a request of each kind
# for each item and scene.
slots:
  item: item
  scene: scene

requests:
  - name: bring
    summary: Bring it to me (to where I sit)
    phrases:
      - bring {item} to the person
      - bring {item} to me
      - fetch {item} to the person
      - fetch {item} to me
    goal: (position {item} {person})

  - name: hand
    summary: Hand it to me (into my hand)
    phrases:
      - hand {item} to the person
      - hand {item} to me
      - give {item} to the person
      - give {item} to me
      - bring {item} to my mouth
      - fetch {item} to my mouth
    goal: (person-holds {item})

  - name: put
    summary: Put it on a piece of furniture
    phrases:
      - put {item} on {scene}
      - put {item} in {scene}
      - put {item} onto {scene}
      - put {item} into {scene}
      - place {item} on {scene}
      - place {item} in {scene}
      - place {item} onto {scene}
      - place {item} into {scene}
    goal: (in-scene {item} {scene})
