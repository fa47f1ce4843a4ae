<?xml version="1.0" encoding="UTF-8"?>
<!-- A small scenario for the `midas exec` tests: counts to three, waits for an event, ends. -->
<Model_Xml xmlns="http://www.Root.com/schema">
  <IsenPropertiesSet xmlns="" name="pick">
    <constant name="limit" type="integer" contents="3"/>
    <variable name="n" type="integer" contents="0"/>
    <sequence name="Main">
      <state name="Count" type="INITIAL_STATE">
        <on_do><action>$n = Add(A=$n, B=1)</action></on_do>
        <on_condition>
          <condition>GreaterEqual(A=$n, B=$limit)</condition>
          <action>DisplayMessage(Message="counted")</action>
          <transition next_state="Wait"/>
        </on_condition>
      </state>
      <state name="Wait" type="NORMAL_STATE">
        <on_event name="Go">
          <transition next_state="Done"/>
        </on_event>
      </state>
      <state name="Done" type="FINAL_STATE">
        <on_entry><action>Log(Message="done")</action></on_entry>
      </state>
      <state name="AllStates" type="NORMAL_STATE">
        <on_event name="Emergency">
          <transition next_state="Halted"/>
        </on_event>
      </state>
      <state name="Halted" type="FINAL_STATE"/>
    </sequence>
    <agent name="Picker" start_sequence="Main" start_priority="1"/>
  </IsenPropertiesSet>
</Model_Xml>
