<?xml version="1.0" encoding="UTF-8"?>
<!-- For the SCXML engine check (tests/scxml): what an SCXML mapping of ISEN gets wrong easily.
     AllStates and the current state share the event Go (AllStates takes the first occurrence of
     a tick, the state fires only on a second); AllStates' transitions (Jump, Stop) leave the
     current state without leaving the agent; a held condition (the AllStates watchdog, true
     once 2 s are spent in a state) ends the agent once; a condition without a transition (First)
     fires once per tick; an event named done; a FINAL_STATE with ON_DO and a trigger. -->
<Model_Xml xmlns="http://www.Root.com/schema">
  <IsenPropertiesSet xmlns="" name="all states first: a test">
    <constant name="limit" type="integer" contents="3"/>
    <variable name="n" type="integer" contents="0"/>
    <variable name="late" type="boolean" contents="false"/>
    <sequence name="Main">
      <state name="AllStates" type="NORMAL_STATE">
        <on_entry><action>Log(Message="the agent starts")</action></on_entry>
        <on_do><action>$n = Add(A=$n, B=1)</action></on_do>
        <on_exit><action>Log(Message="the agent ends")</action></on_exit>
        <on_event name="Go">
          <action>Log(Message="AllStates took Go")</action>
        </on_event>
        <on_event name="Stop">
          <action>Log(Message="stop")</action>
          <transition note="emergency" next_state="Stopped"/>
        </on_event>
        <on_event name="Jump">
          <transition next_state="Second"/>
        </on_event>
        <on_condition>
          <condition>$late = WaitFor(Milliseconds=2000)</condition>
          <action>Log(Message="too long in one state")</action>
          <transition note="watchdog" next_state="Stopped"/>
        </on_condition>
      </state>
      <state name="First" type="INITIAL_STATE">
        <on_entry><action>Log(Message="first")</action></on_entry>
        <on_exit><action>Log(Message="leaving first")</action></on_exit>
        <on_event name="Go">
          <transition next_state="Second"/>
        </on_event>
        <on_condition>
          <condition>GreaterEqual(A=$n, B=$limit)</condition>
          <action>Log(Message="counted")</action>
        </on_condition>
      </state>
      <state name="Second" type="NORMAL_STATE">
        <on_entry><action>RaiseEvent(Event="done")</action></on_entry>
        <on_exit><action>Log(Message="leaving second")</action></on_exit>
        <on_event name="done">
          <action>Log(Message="done received")</action>
          <transition next_state="Third"/>
        </on_event>
      </state>
      <state name="Third" type="NORMAL_STATE">
        <on_event name="Stop">
          <transition next_state="Completed"/>
        </on_event>
        <on_event name="Finish">
          <transition next_state="Completed"/>
        </on_event>
      </state>
      <state name="Completed" type="FINAL_STATE">
        <on_entry><action>Log(Message="completed")</action></on_entry>
        <on_do><action>Log(Message="never: a final state ends its agent")</action></on_do>
        <on_exit><action>Log(Message="leaving completed")</action></on_exit>
        <on_event name="Finish">
          <transition next_state="First"/>
        </on_event>
      </state>
      <state name="Stopped" type="FINAL_STATE">
        <on_entry><action>Log(Message="stopped")</action></on_entry>
      </state>
    </sequence>
    <agent name="Automate 1" start_sequence="Main" start_priority="1"/>
  </IsenPropertiesSet>
</Model_Xml>
