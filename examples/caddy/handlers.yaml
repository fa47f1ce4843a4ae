# caddy's handler library: how each operator of domain.pddl is carried out, as states of a
# scenario (docs/handlers.md for the format, robot.yaml for the commands and their events). In short:
#
#   command handlers (start an action; its end comes back as an event)
#     DriveTo(Goal=WORD)              -> Wheels_Arrived | Wheels_Blocked
#     Halt()
#     AskToLoad(Item=WORD)            -> Tray_Loaded | Tray_Refused
#     AskToTake(Item=WORD)            -> Tray_Unloaded | Tray_Refused
#     PresentOnTray(Item=WORD, Place=WORD) -> Tray_Presented | Tray_Refused
#     OpenDoor(Door=WORD)             -> Door_Opened | Door_Jammed
#     KettleOn()                      -> Kettle_On | Kettle_Fault
#     KettleWait()                    -> Kettle_Boiled | Kettle_Fault
#   events from the person
#     StopButton_Pressed

domain: caddy
scenario: caddy scenario
sequence: Helping
agent: {name: Caddy, priority: 1}

constants:
  - {name: NORMAL, type: integer, contents: 1}
  - {name: HIGH, type: integer, contents: 2}

emergency:
  triggers:
    - event: StopButton_Pressed
      actions:
        - Halt()
        - DisplayMessage(Message="Emergency stop", Type=$HIGH)
      next_state: PlanFailed
      note: emergency stop

completed:
  on_entry:
    - DisplayMessage(Message="Done", Type=$NORMAL)
    - DisplayAgentStatus(Brief=false)

failed:
  on_entry:
    - Halt()
    - DisplayMessage(Message="I could not finish; I have stopped", Type=$HIGH)
    - DisplayAgentStatus(Brief=false)

operators:
  drive:
    parameters: ?from ?to
    note: drive from ?from to ?to
    on_entry:
      - DisplayAgentStatus(Brief=true)
      - DriveTo(Goal=?to)
    completion_event: Wheels_Arrived
    failure_events: Wheels_Blocked
    on_failure:
      - Halt()
    timeout: 300

  drive-through:
    parameters: ?from ?to ?d
    note: drive from ?from to ?to through the ?d
    on_entry:
      - DisplayAgentStatus(Brief=true)
      - DriveTo(Goal=?to)
    completion_event: Wheels_Arrived
    failure_events: Wheels_Blocked
    on_failure:
      - Halt()
    timeout: 300

  open-door:
    parameters: ?d
    note: have the home open the ?d
    on_entry:
      - DisplayMessage(Message="Opening the ?d", Type=$NORMAL)
      - OpenDoor(Door=?d)
    completion_event: Door_Opened
    failure_events: Door_Jammed
    timeout: 60

  switch-on:
    parameters: ?k
    note: switch the ?k on
    on_entry:
      - DisplayMessage(Message="Switching the ?k on", Type=$NORMAL)
      - KettleOn()
    completion_event: Kettle_On
    failure_events: Kettle_Fault
    timeout: 10

  ask-to-load:
    parameters: ?i ?w
    note: ask the person to put the ?i on the tray
    on_entry:
      - DisplayMessage(Message="Please put the ?i on my tray", Type=$HIGH)
      - AskToLoad(Item=?i)
    completion_event: Tray_Loaded
    failure_events: Tray_Refused
    timeout: 120

  ask-to-load-from:
    parameters: ?i ?p ?w
    note: ask the person to put the ?i from the ?p on the tray
    on_entry:
      - DisplayMessage(Message="Please put the ?i from the ?p on my tray", Type=$HIGH)
      - AskToLoad(Item=?i)
    completion_event: Tray_Loaded
    failure_events: Tray_Refused
    timeout: 120

  ask-to-take:
    parameters: ?i ?w
    note: ask the person to take the ?i from the tray
    on_entry:
      - 'DisplayMessage(Message="Here is the ?i: please take it from my tray", Type=$HIGH)'
      - AskToTake(Item=?i)
    completion_event: Tray_Unloaded
    on_completion:
      - DisplayMessage(Message="The ?i is yours", Type=$NORMAL)
    failure_events: Tray_Refused
    timeout: 120

  present:
    parameters: ?i ?p ?w
    note: wait with the ?i on the tray at the ?p
    on_entry:
      - PresentOnTray(Item=?i, Place=?p)
    completion_event: Tray_Presented
    on_completion:
      - DisplayMessage(Message="The ?i is on my tray at the ?p", Type=$NORMAL)
    failure_events: Tray_Refused
    timeout: 20

  tell-when-ready:
    parameters: ?k ?p ?w
    note: wait by the ?k until it is ready, then tell the person
    on_entry:
      - DisplayMessage(Message="Waiting for the ?k", Type=$NORMAL)
      - KettleWait()
    completion_event: Kettle_Boiled
    on_completion:
      - DisplayMessage(Message="The water is ready", Type=$HIGH)
    failure_events: Kettle_Fault
    timeout: 600
