<?xml version="1.0" encoding="UTF-8"?>
<!-- Well-formed, but its calls do not fit the built-in handlers: `midas exec` refuses it. -->
<Model_Xml xmlns="http://www.Root.com/schema">
  <IsenPropertiesSet xmlns="">
    <constant name="limit" type="integer" contents="3"/>
    <variable name="name" type="string" contents="robot"/>
    <sequence name="Main">
      <state name="Start" type="INITIAL_STATE">
        <on_entry><action>DisplayMesage(Message="hello")</action></on_entry>
        <on_do><action>$name = Add(A=1, B=2)</action></on_do>
        <on_condition>
          <condition>Less(A=$name, B=3)</condition>
          <transition next_state="End"/>
        </on_condition>
      </state>
      <state name="End" type="FINAL_STATE"/>
    </sequence>
    <agent name="Robot" start_sequence="Main"/>
  </IsenPropertiesSet>
</Model_Xml>
