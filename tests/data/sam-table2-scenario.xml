<?xml version="1.0" encoding="UTF-8"?>
<Model_Xml xmlns="http://www.Root.com/schema">
  <IsenPropertiesSet xmlns="" name="sam scenario">
    <constant name="LOW" type="integer" contents="0" />
    <constant name="NORMAL" type="integer" contents="1" />
    <constant name="HIGH" type="integer" contents="2" />
    <constant name="barrier_stroke" type="integer" contents="150" />
    <sequence name="Collection1">
      <state name="AllStates" type="NORMAL_STATE" note="emergency catcher, always active">
        <on_event name="User_EmergencyStop">
          <action>CommandArmStop()</action>
          <action>CommandBaseStop()</action>
          <action>DisplayMessage(Message="Emergency stop", Type=$HIGH)</action>
          <transition note="emergency stop" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>Base_IsBumperPressed()</condition>
          <action>CommandBaseStop()</action>
          <action>CommandArmStop()</action>
          <action>DisplayMessage(Message="The base has touched an obstacle", Type=$HIGH)</action>
          <transition note="bumper pressed" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="arm-position-for-transportation ptr3 rotr3 ptrt rotrt" type="INITIAL_STATE" note="fold the arm into the transport pose ptrt">
        <on_entry>
          <action>CommandArmMoveCartesian(Position=ptrt, Rotation=rotrt)</action>
        </on_entry>
        <on_event name="Manus_ArmCommandFulfilled">
          <transition note="Manus_ArmCommandFulfilled" next_state="move-mobile-base pt1 pt2 ptrt rotrt abm" />
        </on_event>
        <on_event name="Manus_ArmCommandFailed">
          <action>CommandArmStop()</action>
          <transition note="failed: Manus_ArmCommandFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=60)</condition>
          <action>CommandArmStop()</action>
          <transition note="time-out after 60 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="move-mobile-base pt1 pt2 ptrt rotrt abm" type="NORMAL_STATE" note="drive from pt1 to pt2">
        <on_entry>
          <action>DisplayAgentStatus(Brief=true)</action>
          <action>CommandBaseMoveTo(Target=pt2, Heading=abm)</action>
        </on_entry>
        <on_event name="Base_MoveFulfilled">
          <transition note="Base_MoveFulfilled" next_state="arm-position-in-front-of-scene table ptrt rotrt ptr1 rotr1 pt2 abm" />
        </on_event>
        <on_event name="Base_MoveFailed">
          <action>CommandBaseStop()</action>
          <transition note="failed: Base_MoveFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=300)</condition>
          <action>CommandBaseStop()</action>
          <transition note="time-out after 300 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="arm-position-in-front-of-scene table ptrt rotrt ptr1 rotr1 pt2 abm" type="NORMAL_STATE" note="bring the gripper in front of the table">
        <on_entry>
          <action>CommandArmMoveCartesian(Position=ptr1, Rotation=rotr1)</action>
        </on_entry>
        <on_event name="Manus_ArmCommandFulfilled">
          <transition note="Manus_ArmCommandFulfilled" next_state="choose-object-in-scene table migralgine ptr1 rotr1" />
        </on_event>
        <on_event name="Manus_ArmCommandFailed">
          <action>CommandArmStop()</action>
          <transition note="failed: Manus_ArmCommandFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=60)</condition>
          <action>CommandArmStop()</action>
          <transition note="time-out after 60 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="choose-object-in-scene table migralgine ptr1 rotr1" type="NORMAL_STATE" note="recognise the migralgine that the person chose on the table">
        <on_entry>
          <action>DisplayMessage(Message="Looking for the migralgine on the table", Type=$NORMAL)</action>
          <action>CommandCameraRecognize(Scene=table, Object=migralgine)</action>
        </on_entry>
        <on_event name="Camera_ObjectRecognized">
          <transition note="Camera_ObjectRecognized" next_state="arm-position-in-front-of-object migralgine ptr1 rotr1 ptr2 rotr2" />
        </on_event>
        <on_event name="Camera_ObjectNotFound">
          <transition note="failed: Camera_ObjectNotFound" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=60)</condition>
          <transition note="time-out after 60 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="arm-position-in-front-of-object migralgine ptr1 rotr1 ptr2 rotr2" type="NORMAL_STATE" note="move the base closer to the migralgine if it lies out of the arm's reach">
        <on_entry>
          <action>CommandBaseApproach(Object=migralgine)</action>
        </on_entry>
        <on_event name="Base_ApproachFulfilled">
          <transition note="Base_ApproachFulfilled" next_state="arm-position-in-front-of-object migralgine ptr1 rotr1 ptr2 rotr2 [arm]" />
        </on_event>
        <on_event name="Base_ApproachFailed">
          <action>CommandBaseStop()</action>
          <transition note="failed: Base_ApproachFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=120)</condition>
          <action>CommandBaseStop()</action>
          <transition note="time-out after 120 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="arm-position-in-front-of-object migralgine ptr1 rotr1 ptr2 rotr2 [arm]" type="NORMAL_STATE" note="bring the gripper in front of the migralgine">
        <on_entry>
          <action>CommandArmMoveCartesian(Position=ptr2, Rotation=rotr2)</action>
        </on_entry>
        <on_event name="Manus_ArmCommandFulfilled">
          <transition note="Manus_ArmCommandFulfilled" next_state="open-clamp" />
        </on_event>
        <on_event name="Manus_ArmCommandFailed">
          <action>CommandArmStop()</action>
          <transition note="failed: Manus_ArmCommandFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=60)</condition>
          <action>CommandArmStop()</action>
          <transition note="time-out after 60 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="open-clamp" type="NORMAL_STATE" note="open the gripper">
        <on_entry>
          <action>CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)</action>
        </on_entry>
        <on_event name="Manus_ArmCommandFulfilled">
          <transition note="Manus_ArmCommandFulfilled" next_state="blindly-move-gripper-towards-object migralgine ptr2 rotr2 pt2 abm" />
        </on_event>
        <on_event name="Manus_ArmCommandFailed">
          <transition note="failed: Manus_ArmCommandFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=20)</condition>
          <transition note="time-out after 20 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="blindly-move-gripper-towards-object migralgine ptr2 rotr2 pt2 abm" type="NORMAL_STATE" note="move the open gripper forward until the migralgine crosses the optical barrier">
        <on_entry>
          <action>CommandArmMoveUntilBarrier(Object=migralgine, MaxDistance=$barrier_stroke)</action>
        </on_entry>
        <on_event name="Manus_OpticalBarrierCrossed">
          <transition note="Manus_OpticalBarrierCrossed" next_state="close-clamp-on-object migralgine ptr2 rotr2 pt2 abm table" />
        </on_event>
        <on_event name="Manus_ArmCommandFailed">
          <action>CommandArmStop()</action>
          <transition note="failed: Manus_ArmCommandFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=30)</condition>
          <action>CommandArmStop()</action>
          <transition note="time-out after 30 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="close-clamp-on-object migralgine ptr2 rotr2 pt2 abm table" type="NORMAL_STATE" note="close the gripper on the migralgine">
        <on_entry>
          <action>CommandGripperClose(GripperAction=SCLOSE_GRIPPER_ON_OBJECT)</action>
        </on_entry>
        <on_event name="Manus_ArmCommandFulfilled">
          <transition note="Manus_ArmCommandFulfilled" next_state="arm-position-for-transportation ptr2 rotr2 ptrt rotrt" />
        </on_event>
        <on_event name="Manus_ArmCommandFailed">
          <transition note="failed: Manus_ArmCommandFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=20)</condition>
          <transition note="time-out after 20 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="arm-position-for-transportation ptr2 rotr2 ptrt rotrt" type="NORMAL_STATE" note="fold the arm into the transport pose ptrt">
        <on_entry>
          <action>CommandArmMoveCartesian(Position=ptrt, Rotation=rotrt)</action>
        </on_entry>
        <on_event name="Manus_ArmCommandFulfilled">
          <transition note="Manus_ArmCommandFulfilled" next_state="move-mobile-base pt2 pt3 ptrt rotrt abm" />
        </on_event>
        <on_event name="Manus_ArmCommandFailed">
          <action>CommandArmStop()</action>
          <transition note="failed: Manus_ArmCommandFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=60)</condition>
          <action>CommandArmStop()</action>
          <transition note="time-out after 60 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="move-mobile-base pt2 pt3 ptrt rotrt abm" type="NORMAL_STATE" note="drive from pt2 to pt3">
        <on_entry>
          <action>DisplayAgentStatus(Brief=true)</action>
          <action>CommandBaseMoveTo(Target=pt3, Heading=abm)</action>
        </on_entry>
        <on_event name="Base_MoveFulfilled">
          <transition note="Base_MoveFulfilled" next_state="move-mobile-base pt3 pt4 ptrt rotrt abm" />
        </on_event>
        <on_event name="Base_MoveFailed">
          <action>CommandBaseStop()</action>
          <transition note="failed: Base_MoveFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=300)</condition>
          <action>CommandBaseStop()</action>
          <transition note="time-out after 300 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="move-mobile-base pt3 pt4 ptrt rotrt abm" type="NORMAL_STATE" note="drive from pt3 to pt4">
        <on_entry>
          <action>DisplayAgentStatus(Brief=true)</action>
          <action>CommandBaseMoveTo(Target=pt4, Heading=abm)</action>
        </on_entry>
        <on_event name="Base_MoveFulfilled">
          <transition note="Base_MoveFulfilled" next_state="move-mobile-base pt4 pt5 ptrt rotrt abm" />
        </on_event>
        <on_event name="Base_MoveFailed">
          <action>CommandBaseStop()</action>
          <transition note="failed: Base_MoveFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=300)</condition>
          <action>CommandBaseStop()</action>
          <transition note="time-out after 300 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="move-mobile-base pt4 pt5 ptrt rotrt abm" type="NORMAL_STATE" note="drive from pt4 to pt5">
        <on_entry>
          <action>DisplayAgentStatus(Brief=true)</action>
          <action>CommandBaseMoveTo(Target=pt5, Heading=abm)</action>
        </on_entry>
        <on_event name="Base_MoveFulfilled">
          <transition note="Base_MoveFulfilled" next_state="arm-position-for-drop ptrt rotrt ptrd rotrd" />
        </on_event>
        <on_event name="Base_MoveFailed">
          <action>CommandBaseStop()</action>
          <transition note="failed: Base_MoveFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=300)</condition>
          <action>CommandBaseStop()</action>
          <transition note="time-out after 300 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="arm-position-for-drop ptrt rotrt ptrd rotrd" type="NORMAL_STATE" note="bring the gripper from ptrt to the drop pose ptrd">
        <on_entry>
          <action>CommandArmMoveCartesian(Position=ptrd, Rotation=rotrd)</action>
        </on_entry>
        <on_event name="Manus_ArmCommandFulfilled">
          <transition note="Manus_ArmCommandFulfilled" next_state="drop-object migralgine pt5 abm ptrd rotrd" />
        </on_event>
        <on_event name="Manus_ArmCommandFailed">
          <action>CommandArmStop()</action>
          <transition note="failed: Manus_ArmCommandFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=60)</condition>
          <action>CommandArmStop()</action>
          <transition note="time-out after 60 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="drop-object migralgine pt5 abm ptrd rotrd" type="NORMAL_STATE" note="open the gripper holding the migralgine">
        <on_entry>
          <action>DisplayAgentStatus(Brief=true)</action>
          <action>CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)</action>
        </on_entry>
        <on_event name="Manus_ArmCommandFulfilled">
          <action>DisplayMessage(Message="I have put the migralgine down here", Type=$HIGH)</action>
          <transition note="Manus_ArmCommandFulfilled" next_state="PlanCompleted" />
        </on_event>
        <on_event name="Manus_ArmCommandFailed">
          <transition note="failed: Manus_ArmCommandFailed" next_state="PlanFailed" />
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=20)</condition>
          <transition note="time-out after 20 s" next_state="PlanFailed" />
        </on_condition>
      </state>
      <state name="PlanCompleted" type="FINAL_STATE" note="every action of the plan is done">
        <on_entry>
          <action>DisplayMessage(Message="Task done", Type=$NORMAL)</action>
          <action>DisplayAgentStatus(Brief=false)</action>
        </on_entry>
      </state>
      <state name="PlanFailed" type="FINAL_STATE" note="an action failed or timed out">
        <on_entry>
          <action>CommandArmStop()</action>
          <action>CommandBaseStop()</action>
          <action>DisplayMessage(Message="I have stopped: this plan did not work", Type=$HIGH)</action>
          <action>DisplayAgentStatus(Brief=false)</action>
        </on_entry>
      </state>
    </sequence>
    <agent name="Automate1" start_sequence="Collection1" start_priority="1" />
  </IsenPropertiesSet>
</Model_Xml>
