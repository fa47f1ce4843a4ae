# What Mr Okafor can ask caddy, in his words. Each request has phrases, made of words and
# {slot}s, and the goal it means: a PDDL formula of domain.pddl over the slots. A slot names an
# object of a PDDL type by its name or by its label (world.yaml's `label`), with or without "the";
# {person} is the waypoint from which the robot serves the person (world.yaml's person).
# Format: docs/robot-package.md.
slots:
  item: item
  place: place
  appliance: appliance
  door: door

requests:
  - name: tea
    summary: Help me make tea
    phrases:
      - help me make tea
      - make tea
      - help me make a cup of tea
    goal: (and (told-ready kettle) (presented cup worktop))

  - name: take
    summary: Take it over there (I put it on the tray)
    phrases:
      - take {item} to {place}
      - carry {item} to {place}
    goal: (presented {item} {place})

  - name: switch-on
    summary: Switch it on, and tell me when it is ready
    phrases:
      - switch on {appliance}
      - switch {appliance} on
      - boil {appliance}
    goal: (told-ready {appliance})

  - name: open
    summary: Open a door
    phrases:
      - open {door}
    goal: (door-open {door})
