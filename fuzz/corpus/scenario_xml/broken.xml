<Model_Xml><IsenPropertiesSet>
<constant name="x" type="float" contents="1"/>
<sequence name="s"><state name="a"><on_event><transition next_state="b"/></on_event></state></sequence>
</IsenPropertiesSet></Model_Xml>
