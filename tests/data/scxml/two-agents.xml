<?xml version="1.0" encoding="UTF-8"?>
<!-- For the SCXML engine check (tests/scxml): three agents, two of them running the same
     sequence, declared out of their stepping order. The watcher steps after the workers and sees
     the count they stored in the same tick; its internal event Done reaches every agent at the
     next tick; an Emergency is caught by each agent's AllStates, which leaves the current state
     and nothing else of the other agents. -->
<Model_Xml xmlns="http://www.Root.com/schema">
  <IsenPropertiesSet xmlns="" name="two agents">
    <constant name="enough" type="integer" contents="40"/>
    <variable name="count" type="integer" contents="0"/>
    <variable name="copy" type="integer" contents="0"/>
    <sequence name="Worker">
      <state name="AllStates" type="NORMAL_STATE">
        <on_entry><action>Log(Message="a worker starts")</action></on_entry>
        <on_exit><action>Log(Message="a worker ends")</action></on_exit>
        <on_event name="Emergency">
          <action>Log(Message="a worker stops")</action>
          <transition next_state="Halted"/>
        </on_event>
      </state>
      <state name="Work" type="INITIAL_STATE">
        <on_entry><action>Log(Message="work")</action></on_entry>
        <on_do><action>$count = Add(A=$count, B=1)</action></on_do>
        <on_exit><action>Log(Message="no more work")</action></on_exit>
        <on_event name="Pause">
          <transition next_state="Work"/>
        </on_event>
        <on_event name="Done">
          <transition next_state="Finished"/>
        </on_event>
      </state>
      <state name="Finished" type="FINAL_STATE">
        <on_exit><action>Log(Message="finished")</action></on_exit>
      </state>
      <state name="Halted" type="FINAL_STATE"/>
    </sequence>
    <sequence name="Watcher">
      <state name="AllStates" type="NORMAL_STATE">
        <on_entry><action>Log(Message="the watcher starts")</action></on_entry>
        <on_event name="Emergency">
          <action>Log(Message="the watcher stops")</action>
          <transition next_state="Safe"/>
        </on_event>
      </state>
      <state name="Watch" type="INITIAL_STATE">
        <on_do><action>$copy = Set(Value=$count)</action></on_do>
        <on_condition>
          <condition>GreaterEqual(A=$copy, B=$enough)</condition>
          <action>RaiseEvent(Event="Done")</action>
          <transition next_state="Waiting"/>
        </on_condition>
      </state>
      <state name="Waiting" type="NORMAL_STATE">
        <on_event name="Done">
          <transition next_state="Over"/>
        </on_event>
      </state>
      <state name="Over" type="FINAL_STATE"/>
      <state name="Safe" type="FINAL_STATE"/>
    </sequence>
    <agent name="Watcher" start_sequence="Watcher" start_priority="2"/>
    <agent name="Worker" start_sequence="Worker" start_priority="1"/>
    <agent name="Second worker" start_sequence="Worker" start_priority="1"/>
  </IsenPropertiesSet>
</Model_Xml>
