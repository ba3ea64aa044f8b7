<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="x := 1"/>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
      <ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure><ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>
      <Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess><ScriptCondition code="x + 1 == 2"/></Parallel>
      <WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/><Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>
      <Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter><ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess></ReactiveSequence></Sequence></Fallback>
      <IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess><ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>
    </Sequence>
  </BehaviorTree>
</root>
