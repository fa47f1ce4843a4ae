# caddy: a mobile base with a tray and no arm, a touch screen for the person, and two devices of
# the home it drives: the kitchen's motorised door and the kettle (a smart plug). The person
# loads the tray and unloads it. Format: docs/robot-package.md; the simulated components that
# stand in for these: docs/robot.md ("The generic simulated components").
name: caddy
emergency_event: StopButton_Pressed
display: screen

components:
  wheels:
    simulation: base
    commands:
      go:
        handler: DriveTo
        summary: drives to a waypoint
        args:
          - {param: Goal, field: goal, carries: target, type: waypoint}
        answers: [Wheels_Arrived, Wheels_Blocked]
        simulates: drive_to
        drives_to: goal
      halt:
        handler: Halt
        summary: stops at once
        stop: true
        simulates: halt
    events:
      Wheels_Arrived: {summary: the robot stands at the goal}
      Wheels_Blocked: {summary: no route or a closed door on it, failure: true, observes: {door_closed: door}}

  tray:
    simulation: tray
    commands:
      ask_load:
        handler: AskToLoad
        summary: asks the person to put the item on the tray (they hold it, or it lies within their reach)
        args:
          - {param: Item, field: item, carries: object, type: item}
        answers: [Tray_Loaded, Tray_Refused]
        simulates: load
      ask_take:
        handler: AskToTake
        summary: asks the person to take the item from the tray
        args:
          - {param: Item, field: item, carries: object, type: item}
        answers: [Tray_Unloaded, Tray_Refused]
        simulates: offer
      present:
        handler: PresentOnTray
        summary: shows the item on the tray at a place, for the person to take when they come
        args:
          - {param: Item, field: item, carries: object, type: item}
          - {param: Place, field: place, carries: scene, type: place}
        answers: [Tray_Presented, Tray_Refused]
    events:
      Tray_Loaded: {summary: the item lies on the tray}
      Tray_Unloaded: {summary: the person took the item}
      Tray_Presented: {summary: the item waits on the tray at the place}
      Tray_Refused: {summary: the person could not reach it or the tray did not carry it, failure: true, observes: retry}
      Tray_ItemTaken: {summary: the person took an item from the tray, simulates: taken}

  kitchen_door:         # the home's door motor, driven by the robot
    simulation: door
    commands:
      open:
        handler: OpenDoor
        summary: the home opens the motorised door
        args:
          - {param: Door, field: door, type: door}
        answers: [Door_Opened, Door_Jammed]
        simulates: swing_open
    events:
      Door_Opened: {summary: the door stands open}
      Door_Jammed: {summary: the motor ran and the door did not move, failure: true, observes: {door_stuck: door}}

  kettle:               # the kettle's smart plug
    simulation: appliance
    settings: {ready_after_s: 90}
    commands:
      switch_on:
        handler: KettleOn
        summary: switches the kettle on
        answers: [Kettle_On, Kettle_Fault]
      wait_boiled:
        handler: KettleWait
        summary: answers when the water has boiled (at once if it has)
        answers: [Kettle_Boiled, Kettle_Fault]
        simulates: await_ready
    events:
      Kettle_On: {summary: the kettle heats}
      Kettle_Boiled: {summary: the water is ready}
      Kettle_Fault: {summary: the kettle is off or broken, failure: true, observes: retry}
      Kettle_Ready: {summary: the water has boiled (sent once and unasked), simulates: ready}

  screen:
    simulation: display
    commands:
      say:              # sent by the run itself: what DisplayMessage and DisplayAgentStatus show
        summary: shows a line to the person and reads it out
        args:
          - {param: Text, field: line, carries: text, type: text}
          - {param: Type, field: level, carries: type, type: word}
        simulates: show_line

  owner:                # what the person presses
    simulation: person
    events:
      StopButton_Pressed: {summary: the person pressed the robot's stop button}
