<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Fallback>
      <Timeout msec="50">
        <Sleep msec="100"/>
      </Timeout>
      <Sleep name="short" msec="20"/>
    </Fallback>
  </BehaviorTree>
</root>
