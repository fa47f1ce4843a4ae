<?xml version="1.0"?>
<Model_Xml xmlns="http://www.Root.com/schema">
  <IsenPropertiesSet xmlns="" name="every construct">
    <constant name="pose" type="VECTOR" contents="( 0.5, -1e-3 ,2 )"/>
    <variable name="found" type="boolean"/>
    <variable name="tries" type="integer" contents="3"/>
    <variable name="text" type="string" contents="  spaced &amp; &quot;quoted&quot; "/>
    <sequence name="main">
      <state name="AllStates" type="NORMAL_STATE">
        <on_do><action>WatchDog()</action></on_do>
        <on_event name="User_EmergencyStop">
          <action>CommandArmStop()</action>
          <transition note="emergency" next_state="failed"/>
        </on_event>
      </state>
      <state name="look" type="INITIAL_STATE" note="look around">
        <on_entry><action>$found = CommandCameraRecognize(Object=migralgine, Pose=$pose)</action></on_entry>
        <on_condition note="seen">
          <condition>IsTrue(Value=$found)</condition>
          <action>Log(Message="seen &lt;it&gt;")</action>
          <transition next_state="done"/>
        </on_condition>
        <on_event name="Tick" note="count down">
          <action>$tries = Decrement(Value=$tries)</action>
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=30)</condition>
          <transition note="time-out" next_state="failed"/>
        </on_condition>
      </state>
      <state name="done" type="FINAL_STATE"/>
      <state name="failed" type="FINAL_STATE"/>
    </sequence>
    <agent name="robot" start_sequence="main" start_priority="2"/>
  </IsenPropertiesSet>
</Model_Xml>
