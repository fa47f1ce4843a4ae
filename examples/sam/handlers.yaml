# Handler library of the SAM robot (examples/sam/domain.pddl): how `midas translate` turns each
# of the sixteen operators into a state of the ISEN scenario. Format: docs/scenarios.md.
# Handlers and events, with their arguments and what they do: docs/handlers.md. In short:
#
#   command handlers (start an action; its end comes back as an event)
#     CommandBaseMoveTo(Target=WORD, Heading=WORD)      -> Base_MoveFulfilled | Base_MoveFailed
#     CommandBaseApproach(Object=WORD)                  -> Base_ApproachFulfilled | Base_ApproachFailed
#                                                       (closer until the object is within the arm's reach)
#     CommandBaseStop()
#     CommandArmMoveCartesian(Position=WORD, Rotation=WORD)
#                                                       -> Manus_ArmCommandFulfilled | Manus_ArmCommandFailed
#     CommandArmMoveUntilBarrier(Object=WORD, MaxDistance=INTEGER)
#                                                       -> Manus_OpticalBarrierCrossed | Manus_ArmCommandFailed
#     CommandArmOpenDoor(Door=WORD)                     -> Manus_ArmCommandFulfilled | Manus_ArmCommandFailed
#     CommandArmStop()
#     CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)
#     CommandGripperClose(GripperAction=SCLOSE_GRIPPER_FULL | SCLOSE_GRIPPER_ON_OBJECT)
#                                                       -> Manus_ArmCommandFulfilled | Manus_ArmCommandFailed
#     CommandCameraRecognize(Scene=WORD, Object=WORD)   -> Camera_ObjectRecognized | Camera_ObjectNotFound
#
# An operator is one state of the scenario, or several in a row with `stages:` (each with its
# own on_entry, completion_event, failure_events, on_failure, timeout); the first state keeps the
# step's name, a later one is named "<step> [NAME]" (docs/scenarios.md).
#
#   display handlers (immediate)
#     DisplayMessage(Message=STRING, Type=INTEGER)      Type: $LOW, $NORMAL or $HIGH
#     DisplayAgentStatus(Brief=BOOLEAN)
#   conditions (return BOOLEAN)
#     Base_IsBumperPressed()
#     ElapsedInState(Seconds=INTEGER)                   built into the executor; used for time-outs
#   events from the person
#     User_EmergencyStop
#
# Poses and places are passed as the plan's symbols (ptr2, rotr2, pt5): the robot looks up
# their coordinates in its world model, as the seed's arm "infers at execution time the desired
# motion" from a symbolic 3D point.
#
# Calls are written one per line in block lists ("- Call(...)"): in a [flow, list] the commas
# between arguments would split the call. Quote a call with '...' if it contains ": " or " #".

domain: sam
scenario: sam scenario
sequence: Collection1
agent: {name: Automate1, priority: 1}

constants:
  - {name: LOW, type: integer, contents: 0}        # message types for DisplayMessage
  - {name: NORMAL, type: integer, contents: 1}
  - {name: HIGH, type: integer, contents: 2}
  - {name: barrier_stroke, type: integer, contents: 150}   # mm the gripper may move blindly

# The seed's emergency catcher, put in AllStates: stop the arm and the base, whatever the state.
emergency:
  triggers:
    - event: User_EmergencyStop
      actions:
        - CommandArmStop()
        - CommandBaseStop()
        - DisplayMessage(Message="Emergency stop", Type=$HIGH)
      next_state: PlanFailed
      note: emergency stop
    - condition: Base_IsBumperPressed()
      actions:
        - CommandBaseStop()
        - CommandArmStop()
        - DisplayMessage(Message="The base has touched an obstacle", Type=$HIGH)
      next_state: PlanFailed
      note: bumper pressed

completed:
  on_entry:
    - DisplayMessage(Message="Task done", Type=$NORMAL)
    - DisplayAgentStatus(Brief=false)

failed:
  on_entry:
    - CommandArmStop()
    - CommandBaseStop()
    - 'DisplayMessage(Message="I have stopped: this plan did not work", Type=$HIGH)'
    - DisplayAgentStatus(Brief=false)

operators:
  move-mobile-base:
    parameters: ?pt1 ?pt2 ?pt ?r ?a
    note: drive from ?pt1 to ?pt2
    on_entry:
      - DisplayAgentStatus(Brief=true)
      - CommandBaseMoveTo(Target=?pt2, Heading=?a)
    completion_event: Base_MoveFulfilled
    failure_events: Base_MoveFailed
    on_failure:
      - CommandBaseStop()
    timeout: 300          # 20 cm/s across the apartment

  move-through-door:
    parameters: ?pt1 ?pt2 ?d ?pt ?r ?a
    note: drive from ?pt1 to ?pt2 through the ?d
    on_entry:
      - DisplayAgentStatus(Brief=true)
      - CommandBaseMoveTo(Target=?pt2, Heading=?a)
    completion_event: Base_MoveFulfilled
    failure_events: Base_MoveFailed
    on_failure:
      - CommandBaseStop()
    timeout: 300

  open-door:
    parameters: ?d ?p ?a ?pt ?r
    note: push the ?d open
    on_entry:
      - DisplayMessage(Message="Opening the ?d", Type=$NORMAL)
      - CommandArmOpenDoor(Door=?d)
    completion_event: Manus_ArmCommandFulfilled
    failure_events: Manus_ArmCommandFailed
    on_failure:
      - CommandArmStop()
    timeout: 60

  arm-position-for-drop:
    parameters: ?pt ?rot ?pt2 ?rot2
    note: bring the gripper from ?pt to the drop pose ?pt2
    on_entry:
      - CommandArmMoveCartesian(Position=?pt2, Rotation=?rot2)
    completion_event: Manus_ArmCommandFulfilled
    failure_events: Manus_ArmCommandFailed
    on_failure:
      - CommandArmStop()
    timeout: 60

  arm-position-in-front-of-scene:
    parameters: ?s ?pt2 ?rot2 ?pt ?rot ?p ?a
    note: bring the gripper in front of the ?s
    on_entry:
      - CommandArmMoveCartesian(Position=?pt, Rotation=?rot)
    completion_event: Manus_ArmCommandFulfilled
    failure_events: Manus_ArmCommandFailed
    on_failure:
      - CommandArmStop()
    timeout: 60

  # Two stages: the base first moves closer if the object lies out of the arm's reach (0 m
  # when it does not), then the arm takes the grasping pose. The plan's step stays one action:
  # metric reach is the robot's business, not the PDDL domain's.
  arm-position-in-front-of-object:
    parameters: ?o ?pt2 ?rot2 ?pt ?rot
    note: bring the gripper in front of the ?o
    stages:
      - name: approach
        note: move the base closer to the ?o if it lies out of the arm's reach
        on_entry:
          - CommandBaseApproach(Object=?o)
        completion_event: Base_ApproachFulfilled
        failure_events: Base_ApproachFailed
        on_failure:
          - CommandBaseStop()
        timeout: 120      # a few metres at 20 cm/s
      - name: arm
        on_entry:
          - CommandArmMoveCartesian(Position=?pt, Rotation=?rot)
        completion_event: Manus_ArmCommandFulfilled
        failure_events: Manus_ArmCommandFailed
        on_failure:
          - CommandArmStop()
        timeout: 60

  arm-position-for-transportation:
    parameters: ?pt1 ?rot1 ?pt2 ?rot2
    note: fold the arm into the transport pose ?pt2
    on_entry:
      - CommandArmMoveCartesian(Position=?pt2, Rotation=?rot2)
    completion_event: Manus_ArmCommandFulfilled
    failure_events: Manus_ArmCommandFailed
    on_failure:
      - CommandArmStop()
    timeout: 60

  open-clamp:
    note: open the gripper
    on_entry:
      - CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)
    completion_event: Manus_ArmCommandFulfilled
    failure_events: Manus_ArmCommandFailed
    timeout: 20

  drop-object:
    parameters: ?o ?pt ?a ?pt2 ?rot2
    note: open the gripper holding the ?o
    on_entry:
      - DisplayAgentStatus(Brief=true)
      - CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)
    completion_event: Manus_ArmCommandFulfilled
    on_completion:
      - DisplayMessage(Message="I have put the ?o down here", Type=$HIGH)
    failure_events: Manus_ArmCommandFailed
    timeout: 20

  close-clamp:
    note: close the empty gripper
    on_entry:
      - CommandGripperClose(GripperAction=SCLOSE_GRIPPER_FULL)
    completion_event: Manus_ArmCommandFulfilled
    failure_events: Manus_ArmCommandFailed
    timeout: 20

  blindly-move-gripper-towards-object:
    parameters: ?o ?pt ?r ?pto ?a
    note: move the open gripper forward until the ?o crosses the optical barrier
    on_entry:
      - CommandArmMoveUntilBarrier(Object=?o, MaxDistance=$barrier_stroke)
    completion_event: Manus_OpticalBarrierCrossed
    failure_events: Manus_ArmCommandFailed
    on_failure:
      - CommandArmStop()
    timeout: 30

  close-clamp-on-object:
    parameters: ?o ?pt ?r ?pto ?a ?s
    note: close the gripper on the ?o
    on_entry:
      - CommandGripperClose(GripperAction=SCLOSE_GRIPPER_ON_OBJECT)
    completion_event: Manus_ArmCommandFulfilled
    failure_events: Manus_ArmCommandFailed
    timeout: 20

  choose-object-in-scene:
    parameters: ?s ?o ?pt ?r
    note: recognise the ?o that the person chose on the ?s
    on_entry:
      - DisplayMessage(Message="Looking for the ?o on the ?s", Type=$NORMAL)
      - CommandCameraRecognize(Scene=?s, Object=?o)
    completion_event: Camera_ObjectRecognized
    failure_events: Camera_ObjectNotFound
    timeout: 60

  arm-position-for-hand-over:
    parameters: ?pt ?rot ?pt2 ?rot2
    note: bring the gripper in front of the person's mouth
    on_entry:
      - CommandArmMoveCartesian(Position=?pt2, Rotation=?rot2)
    completion_event: Manus_ArmCommandFulfilled
    failure_events: Manus_ArmCommandFailed
    on_failure:
      - CommandArmStop()
    timeout: 60

  hand-over-object:
    parameters: ?o ?p ?a ?pt ?rot
    note: give the ?o to the person
    on_entry:
      - DisplayMessage(Message="Here is the ?o", Type=$HIGH)
      - CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)
    completion_event: Manus_ArmCommandFulfilled
    on_completion:
      - DisplayMessage(Message="The ?o is yours", Type=$NORMAL)
    failure_events: Manus_ArmCommandFailed
    timeout: 20

  place-object-in-scene:
    parameters: ?o ?s ?p ?a ?pt ?rot
    note: put the ?o down on the ?s
    on_entry:
      - DisplayAgentStatus(Brief=true)
      - CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)
    completion_event: Manus_ArmCommandFulfilled
    on_completion:
      - DisplayMessage(Message="The ?o is on the ?s", Type=$NORMAL)
    failure_events: Manus_ArmCommandFailed
    timeout: 20
