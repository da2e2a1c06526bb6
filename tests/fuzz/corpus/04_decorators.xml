<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Repeat num_cycles="3"><Inverter><AlwaysFailure/></Inverter></Repeat><RetryUntilSuccessful num_attempts="2"><ForceSuccess><AlwaysFailure/></ForceSuccess></RetryUntilSuccessful><Timeout msec="100"><Delay delay_msec="10"><Sleep msec="5"/></Delay></Timeout><RunOnce then_skip="true"><ForceFailure><AlwaysSuccess/></ForceFailure></RunOnce><KeepRunningUntilFailure><AlwaysFailure/></KeepRunningUntilFailure></Sequence>
  </BehaviorTree>
</root>
