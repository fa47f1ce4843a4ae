<?xml version="1.0" encoding="UTF-8"?>
<!--
  The seed paper's Table 3 ("Structure of a generated scenario"), reconstructed from its OCR text.

  OCR damage mended:
   - "Model Xml" -> Model_Xml; "INITIAL STATE", "NORMAL STATE", "FINAL STATE" -> INITIAL_STATE,
     NORMAL_STATE, FINAL_STATE; "SOPEN _ GRIPPER FULL" -> SOPEN_GRIPPER_FULL;
   - l and i read for 1: "on_entryl" -> on_entry1, "Collectionl"/"Collectioni" -> Collection1,
     "Automatel" -> Automate1, "ptl" -> pt1, "ptrl rotrl" -> ptr1 rotr1;
   - words split at line ends joined again: "move- mobile- base" -> move-mobile-base,
     "arm-position-in-front- of-scene" -> arm-position-in-front-of-scene, the message text
     "Please / Click" -> "Please Click", and the constant c2, whose "<constant name=" the OCR
     had moved several lines down;
   - "event8'" -> event8, and the stray "-]" after that transition dropped.
  Added so that the excerpt is a complete scenario that the reader accepts (the paper shows
  "only 3 states"; these parts are marked "added" below):
   - the constant HIGH, which the last state's displayMessage refers to as $HIGH;
   - the two states the excerpt's transitions lead to, arm-position-in-front-of-scene... and
     close-clamp-on-object..., each leaving on an event like the others (event4, event9).
  Kept as the paper has it: the names blindly-move-towards-object, soda-can and pt15, which differ
  from Table 2's plan (this excerpt comes from an object-dropping scenario, Figure 3).
-->
<Model_Xml xmlns="http://www.Root.com/schema">
  <IsenPropertiesSet xmlns="">
    <constant name="c1" type="string" contents="Display message"/>
    <constant name="c2" type="vector" contents="(11,22,33,44,55,66,77,88,99)"/>
    <constant name="c3" type="boolean" contents="true"/>
    <constant name="c4" type="boolean" contents="false"/>
    <constant name="pi" type="integer" contents="314159"/>
    <!-- added -->
    <constant name="HIGH" type="integer" contents="2"/>
    <sequence name="Collection1">
      <state name="arm-position-for-transportation ptr3 rotr3 ptrt rotrt" type="INITIAL_STATE">
        <on_entry> <action>on_entry1()</action></on_entry>
        <on_event name="event2">
          <transition note="event2" next_state="move-mobile-base pt1 pt2 ptrt rotrt abm"/>
        </on_event>
      </state>
      <state name="move-mobile-base pt1 pt2 ptrt rotrt abm" type="NORMAL_STATE">
        <on_entry>
          <action>on_entry21()</action>
          <action>on_entry22()</action>
          <action>on_entry23()</action>
        </on_entry>
        <on_do> <action>on_do2()</action> </on_do>
        <on_exit> <action>on_exit2()</action> </on_exit>
        <on_event name="event3">
          <transition note="event3" next_state="arm-position-in-front-of-scene table ptrt rotrt ptr1 rotr1"/>
        </on_event>
      </state>
      <!-- added -->
      <state name="arm-position-in-front-of-scene table ptrt rotrt ptr1 rotr1" type="NORMAL_STATE">
        <on_event name="event4">
          <transition note="event4" next_state="blindly-move-towards-object soda-can ptr2 rotr2 pt2 abm"/>
        </on_event>
      </state>
      <state name="blindly-move-towards-object soda-can ptr2 rotr2 pt2 abm" type="NORMAL_STATE">
        <on_entry> <action>on_entry7()</action> </on_entry>
        <on_do> <action>on_do7(c3=$c3)</action> </on_do>
        <on_exit>
          <action>on_exit7(c3=$c3, c4=$c4)</action>
        </on_exit>
        <on_event name="event8">
          <transition note="event8" next_state="close-clamp-on-object soda-can ptr2 rotr2 pt2 abm"/>
        </on_event>
      </state>
      <!-- added -->
      <state name="close-clamp-on-object soda-can ptr2 rotr2 pt2 abm" type="NORMAL_STATE">
        <on_event name="event9">
          <transition note="event9" next_state="open-gripper-holding-object soda-can pt15 abm ptrd rotrd"/>
        </on_event>
      </state>
      <state name="open-gripper-holding-object soda-can pt15 abm ptrd rotrd" type="FINAL_STATE"
             note="Open the gripper">
        <on_entry>
          <action>DisplayAgentStatus(Brief=true)</action>
          <action>CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)</action>
        </on_entry>
        <on_event name="Manus_ArmCommandFulfilled">
          <action>displayMessage(Message="Object drop. Please Click on Arm Drop ", TYPE=$HIGH)</action>
        </on_event>
      </state>
    </sequence>
    <agent name="Automate1" start_sequence="Collection1" start_priority="1"/>
  </IsenPropertiesSet>
</Model_Xml>
