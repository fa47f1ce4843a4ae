# What Mr Okafor can ask caddy, in his words. Each request has phrases, made of words and
# {slot}s, and the goal it means: a PDDL formula of domain.pddl over the slots. A slot names an
# object of a PDDL type by its name, its label (world.yaml's `label`) or its words (words.yaml), a
# place also by its room; {person} is the waypoint from which the robot serves the person
# (world.yaml's person). `understand` says how Mr Okafor's English is read. Format:
# docs/robot-package.md.
slots:
  item: item
  place: place
  appliance: appliance
  door: door

understand:
  polite: [please, could you, can you, would you, will you, could you please, can you please,
           would you mind, i would like you to, i'd like you to, i want you to, caddy, thanks,
           thank you, for me, now]
  ignore: [the, a, an, my, some, that, this, up, our]
  synonyms:
    take: [bring, carry, move, put, fetch, taking, bringing]
    to: [onto, on, into]
    switch on: [turn on, put on, start, heat, heat up]
    switch: [turn]
    make: [brew, prepare, do]
    help me: [help us]
    open: [unlock]
  plurals: [es, s]
  names:
    cup: [tea cup, teacup, mug, my cup]
    kettle: [water]
    kitchen-door: [door, kitchen door]

requests:
  - name: tea
    summary: Help me make tea
    phrases:
      - help me make tea
      - make tea
      - help me make a cup of tea
      - make me tea
      - make me a cup of tea
      - make a cup of tea
      - i would like tea
      - i would like a cup of tea
      - tea
    goal: (and (told-ready kettle) (presented cup worktop))

  - name: take
    summary: Take it to {place} (I put it on the tray)
    confirm: Take {item} to {place}; I will ask you to put it on my tray
    phrases:
      - take {item} to {place}
      - carry {item} to {place}
    goal: (presented {item} {place})

  - name: switch-on
    summary: Switch it on, and tell me when it is ready
    confirm: Switch on {appliance} and tell me when it is ready
    phrases:
      - switch on {appliance}
      - switch {appliance} on
      - boil {appliance}
    goal: (told-ready {appliance})

  - name: open
    summary: Open {door}
    confirm: Open {door}
    phrases:
      - open {door}
    goal: (door-open {door})
