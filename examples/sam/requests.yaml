# What the person can ask SAM, in the person's words. Each request has phrases, made of words and
# {slot}s, and the goal it means: a PDDL formula of domain.pddl over the slots. A slot names an
# object of a PDDL type by its name, its label (world.yaml's `label`) or its words (words.yaml);
# a piece of furniture also by its room ("the bedroom"). {person} is the waypoint from which the
# robot serves the person (world.yaml's person). `understand` says how the person's English is
# read: polite wrappings, words that change nothing, synonyms, plurals.
# Format: docs/robot-package.md. `midas robot examples examples/sam` prints a request of each kind
# for each item and scene.
slots:
  item: item
  scene: scene

understand:
  # Dropped at the start or the end of a request, as often as they come.
  polite: [please, kindly, could you, can you, would you, will you, could you please, can you please,
           would you please, would you mind, would you be so kind as to, i would like you to,
           i'd like you to, i want you to, i need you to, robot, sam, hey, thanks, thank you,
           for me, now, for me please, right away]
  # Dropped anywhere: they change nothing of what is asked.
  ignore: [the, a, an, my, some, that, this, those, these, over, just, up, down, quickly]
  # The person's words read as the word (or words) the phrases use; a word may stand for several
  # ("take": bring or put): each reading is tried.
  synonyms:
    bring: [fetch, get, grab, carry, take, bring back, bringing, fetching, getting]
    bring me: [i would like, i'd like, i want, i need, can i have, could i have, may i have]
    hand: [give, pass, hand over, give over, handing, giving, passing]
    put: [place, set, leave, lay, move, bring, take, carry, putting, placing]
    on: [onto, in, into, upon, to, at]
    me: [myself, us]
    person: [you, her, him, mrs martin]
  plurals: [es, s]
  # More names for the home's objects than their name, label and words (words.yaml).
  names:
    migralgine: [tablets, pills, migraine pills, painkillers, medicine, my medicine]
    glass: [water, glass, drink, glass of water, cup of water]
    book: [novel]

requests:
  - name: bring
    summary: Bring it to me (to where I sit, put down beside me)
    confirm: Bring {item} to me, to put down beside me
    phrases:
      - bring {item} to the person
      - bring {item} to me
      - bring me {item}
      - bring {item} here
      - bring {item}
    goal: (position {item} {person})

  - name: hand
    summary: Hand it to me (held out for me to take from its hand)
    confirm: Hand {item} to me, held out for me to take
    phrases:
      - hand {item} to the person
      - hand {item} to me
      - hand me {item}
      - hand {item}
      - bring {item} to my mouth
      - bring {item} to my hand
      - bring {item} into my hand
    goal: (person-holds {item})

  - name: put
    summary: Put it on {scene}
    confirm: Put {item} on {scene}
    phrases:
      - put {item} on {scene}
      - put {item} back on {scene}
      - put {item} away on {scene}
    goal: (in-scene {item} {scene})

  # Urgent: asked while the robot is busy, it does not wait in the queue; the running request is
  # set aside (the drive stops at once, an arm action finishes), the arm goes to the transport
  # pose, and the robot comes from where it is (docs/supervisor.md, "Requests while busy").
  - name: come
    summary: Stop and come to me
    confirm: Stop what you are doing and come to me
    urgent: true
    phrases:
      - stop and come to me
      - stop and come here
      - come to me
      - come here
      - come to the person
    goal: (mobile-base {person} abm)
