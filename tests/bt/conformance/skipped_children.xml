<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="skip := true"/>
      <Sequence name="inner">
        <AlwaysFailure _skipIf="skip"/>
        <Scripted name="s" statuses="FAILURE" _skipIf="skip"/>
      </Sequence>
      <Scripted name="after" statuses="RUNNING;SUCCESS"/>
    </Sequence>
  </BehaviorTree>
</root>
