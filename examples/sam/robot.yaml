# The SAM robot (the seed paper's): a mobile base, a MANUS arm with its gripper and optical
# barrier, the arm's cameras and the person's screen, plus what the home and the person send.
# For each component: the commands it accepts (with typed arguments, and the scenario's handler
# that sends each), the events it sends and what they tell the supervisor. Format:
# docs/robot-package.md. The simulated components that stand in for them: docs/robot.md.
name: sam
emergency_event: User_EmergencyStop   # what the person's stop button sends; AllStates catches it
display: display                      # where the executor's messages are shown to the person
# An arm stopped between its named poses (an action stopped halfway) goes back to the transport
# pose before a replan: the planner starts from a pose it knows.
return_to_pose: {component: arm, verb: move, fields: {position: ptrt, rotation: rotrt}}

components:
  base:
    simulation: base
    commands:
      move_to:
        handler: CommandBaseMoveTo
        summary: drives the base to a waypoint
        args:
          - {param: Target, field: target, type: point2D}
          - {param: Heading, field: heading, type: angle}
        answers: [Base_MoveFulfilled, Base_MoveFailed]
        drives_to: target
        simulates: drive_to
      approach:
        handler: CommandBaseApproach
        summary: drives the base closer until the object lies within the arm's reach (0 m if it does)
        args:
          - {param: Object, field: object, type: item}
        answers: [Base_ApproachFulfilled, Base_ApproachFailed]
        simulates: approach_item
      stop:
        handler: CommandBaseStop
        summary: stops the base at once
        stop: true
        simulates: halt
    events:
      Base_MoveFulfilled: {summary: the base stands at the target}
      Base_MoveFailed: {summary: no route or a closed door on it, failure: true, observes: {door_closed: door}}
      Base_ApproachFulfilled: {summary: the object lies within the arm's reach}
      Base_ApproachFailed: {summary: the base could not get close enough, failure: true, observes: {door_closed: door}}
      Base_BumperPressed: {summary: the bumper touches something, simulates: bumper_pressed}
      Base_BumperReleased: {summary: the bumper is free again, simulates: bumper_released}
    latches:
      Base_IsBumperPressed: {set_by: Base_BumperPressed, reset_by: Base_BumperReleased,
                             summary: the base's bumper touches something}

  arm:
    simulation: arm
    commands:
      move:
        handler: CommandArmMoveCartesian
        summary: moves the gripper to a named pose
        args:
          - {param: Position, field: position, type: point3D}
          - {param: Rotation, field: rotation, type: rotation3D}
        answers: [Manus_ArmCommandFulfilled, Manus_ArmCommandFailed]
        simulates: move_to_pose
      move_until_barrier:
        handler: CommandArmMoveUntilBarrier
        summary: moves the gripper forward until the object crosses the optical barrier (MaxDistance mm at most)
        args:
          - {param: Object, field: object, type: item}
          - {param: MaxDistance, field: max_distance_mm, carries: stroke_mm, type: integer}
        answers: [Manus_OpticalBarrierCrossed, Manus_ArmCommandFailed]
        simulates: reach_until_barrier
      open_door:
        handler: CommandArmOpenDoor
        summary: pushes the door's handle open (the base within reach of it)
        args:
          - {param: Door, field: door, type: door}
        answers: [Manus_ArmCommandFulfilled, Manus_ArmCommandFailed]
        simulates: push_door
      stop:
        handler: CommandArmStop
        summary: stops the arm at once
        stop: true
        simulates: halt
    events:
      Manus_ArmCommandFulfilled: {summary: the arm or the gripper did what it was told}
      Manus_OpticalBarrierCrossed: {summary: an object is between the jaws}
      Manus_ArmCommandFailed: {summary: the arm or the gripper failed, failure: true, observes: retry}

  gripper:            # part of the MANUS: it answers with the arm's events
    simulation: gripper
    commands:
      open:
        handler: CommandGripperOpen
        summary: opens the gripper
        args:
          - {param: GripperAction, field: action, one_of: [SOPEN_GRIPPER_FULL]}
        simulates: {SOPEN_GRIPPER_FULL: release}
        answers: [Manus_ArmCommandFulfilled, Manus_ArmCommandFailed]
      close:
        handler: CommandGripperClose
        summary: closes the gripper (ON_OBJECT - on the object between the jaws)
        args:
          - {param: GripperAction, field: action, one_of: [SCLOSE_GRIPPER_FULL, SCLOSE_GRIPPER_ON_OBJECT]}
        simulates: {SCLOSE_GRIPPER_FULL: grip, SCLOSE_GRIPPER_ON_OBJECT: grip_object}
        answers: [Manus_ArmCommandFulfilled, Manus_ArmCommandFailed]
    events:
      Manus_ArmCommandFulfilled: {summary: the gripper did what it was told}
      Manus_ArmCommandFailed: {summary: the gripper failed, failure: true, observes: retry}
      User_ObjectTaken: {summary: the person took the object from the open gripper, simulates: taken}

  camera:
    simulation: camera
    commands:
      recognize:
        handler: CommandCameraRecognize
        summary: looks for the object in the scene
        args:
          - {param: Scene, field: scene, type: scene}
          - {param: Object, field: object, type: item}
        answers: [Camera_ObjectRecognized, Camera_ObjectNotFound]
        simulates: look_for
    events:
      Camera_ObjectRecognized: {summary: the object is in the scene}
      Camera_ObjectNotFound: {summary: the object is not in the scene, failure: true, observes: {item_not_found: object}}

  display:
    simulation: display
    commands:
      show:             # sent by the run itself: what DisplayMessage and DisplayAgentStatus show
        summary: shows a line of text to the person
        args:
          - {param: Text, field: text, type: text}
          - {param: Type, field: type, type: word}
        simulates: show_line

  home:               # the home's own devices: door contact sensors
    simulation: home
    events:
      Home_DoorClosed: {summary: a door sensor reports its door closed, observes: {door_closed: door}}
      Home_DoorOpened: {summary: a door sensor reports its door open, observes: {door_open: door}}

  person:             # what the person presses
    simulation: person
    events:
      User_EmergencyStop: {summary: the person pressed the emergency stop}
