<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Script code="a := 1"/><SubTree ID="Sub" value="{a}"/><SubTree ID="Sub2" _autoremap="true"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Script code="value += 1"/>
  </BehaviorTree>
  <BehaviorTree ID="Sub2">
    <SetBlackboard value="42" output_key="out"/>
  </BehaviorTree>
</root>
