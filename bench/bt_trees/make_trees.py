#!/usr/bin/env python3
"""Writes the four trees of the BT speed comparison (issue 13) into this directory. Only
BehaviorTree.CPP 4 built-in nodes, and every tick of each tree returns SUCCESS (the harnesses
re-tick the root and count anything else as a failure):

- wide_mixed.xml: ~1,000 nodes, wide, mixed controls/decorators/ScriptConditions;
- deep_decorators.xml: a 200-deep decorator chain;
- scripts.xml: ~200 Script nodes, 2 statements each;
- nav2_navigate.xml: a Nav2-style navigation tree (replanning, recovery, SubTrees with
  remapping), its Nav2 nodes played by scripts on the blackboard.
"""

import os

HERE = os.path.dirname(os.path.abspath(__file__))


def doc(body, extra=""):
    return (
        '<root BTCPP_format="4" main_tree_to_execute="Main">\n'
        f'  <BehaviorTree ID="Main">\n{body}  </BehaviorTree>\n{extra}</root>\n'
    )


def wide():
    groups = []
    shapes = [
        '<Fallback><ScriptCondition code="x &gt; 1000"/><Sequence><Inverter><AlwaysFailure/></Inverter>'
        '<ReactiveSequence><ScriptCondition code="x &lt; 10"/><ForceSuccess><AlwaysFailure/></ForceSuccess>'
        "</ReactiveSequence></Sequence></Fallback>",
        '<IfThenElse><ScriptCondition code="x == 1"/><Sequence><AlwaysSuccess/><ForceSuccess>'
        '<ScriptCondition code="x != 1"/></ForceSuccess></Sequence><AlwaysFailure/></IfThenElse>',
        '<ReactiveFallback><ScriptCondition code="x &gt;= 2"/><Inverter><ForceFailure>'
        '<ScriptCondition code="x &lt;= 5"/></ForceFailure></Inverter><AlwaysFailure/></ReactiveFallback>',
        '<Parallel success_count="2" failure_count="2"><AlwaysSuccess/><ForceSuccess><AlwaysFailure/></ForceSuccess>'
        '<ScriptCondition code="x + 1 == 2"/></Parallel>',
        '<WhileDoElse><ScriptCondition code="x &lt; 0"/><AlwaysFailure/><Sequence><ScriptCondition code="x &gt; 0"/>'
        "<Inverter><AlwaysFailure/></Inverter></Sequence></WhileDoElse>",
    ]
    nodes = 3
    i = 0
    while nodes < 1000:
        g = shapes[i % len(shapes)]
        groups.append("      " + g + "\n")
        nodes += g.count("<") - g.count("</")
        i += 1
    body = '    <Sequence>\n      <Script code="x := 1"/>\n' + "".join(groups) + "    </Sequence>\n"
    return doc(body), nodes


def deep():
    cycle = ["ForceSuccess", "Inverter", "ForceFailure", "Inverter"]  # innermost first
    chain = [cycle[i % 4] for i in range(200)]
    inner = "<AlwaysSuccess/>"
    for tag in chain:
        inner = f"<{tag}>{inner}</{tag}>"
    return doc("    " + inner + "\n"), 201


def scripts():
    body = '    <Sequence>\n      <Script code="a := 0; b := 0"/>\n'
    for _ in range(200):
        body += '      <Script code="a := a + 1; b := a * 2"/>\n'
    body += "    </Sequence>\n"
    return doc(body), 202


def nav2():
    main = """    <Sequence name="NavigateRecovery">
      <Script code="goal_x := 3.0; goal_y := -1.5; goal_seq := 1; retries := 0; last_seq := -1; path_len := 0.0; error_code := 0"/>
      <Fallback name="RecoveryFallback">
        <ReactiveSequence name="NavigateWithReplanning">
          <ScriptCondition name="GoalValid" code="goal_seq &gt; 0"/>
          <Fallback name="GoalUpdated">
            <ScriptCondition code="goal_seq == last_seq" _skipIf="last_seq == -1"/>
            <Script code="last_seq := goal_seq; replan := true"/>
          </Fallback>
          <SubTree ID="ComputePathToPose" goal_x="{goal_x}" goal_y="{goal_y}" path_len="{path_len}" replan="{replan}"/>
          <SubTree ID="FollowPath" _autoremap="true"/>
        </ReactiveSequence>
        <Sequence name="RecoveryActions">
          <ScriptCondition name="WouldARecoveryHelp" code="error_code != 0"/>
          <SubTree ID="Recoveries" retries="{retries}"/>
        </Sequence>
      </Fallback>
      <Script code="retries := 0" _skipIf="retries == 0"/>
    </Sequence>
"""
    extra = """  <BehaviorTree ID="ComputePathToPose">
    <Sequence name="PlanWithRateLimit">
      <Fallback>
        <ScriptCondition name="IsPathValid" code="!replan &amp;&amp; path_len &gt; 0"/>
        <Sequence name="ComputePath">
          <Script code="dx := goal_x - 0.5; dy := goal_y + 0.25"/>
          <Script code="path_len := dx * dx + dy * dy; replan := false"/>
          <ScriptCondition code="path_len &gt; 0.01"/>
        </Sequence>
      </Fallback>
      <ForceSuccess>
        <Precondition if="path_len &gt; 100" else="SUCCESS">
          <AlwaysFailure/>
        </Precondition>
      </ForceSuccess>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="FollowPath">
    <Sequence name="FollowPathWithChecks">
      <Script code="error_code := 0; progress := path_len * 0.5"/>
      <IfThenElse>
        <ScriptCondition name="GoalReached" code="progress &gt;= path_len"/>
        <Script code="done := true"/>
        <Fallback>
          <Sequence>
            <ScriptCondition name="IsStuck" code="progress &lt; 0"/>
            <Script code="error_code := 105"/>
          </Sequence>
          <ForceSuccess><ScriptCondition name="ControllerOk" code="error_code == 0"/></ForceSuccess>
        </Fallback>
      </IfThenElse>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Recoveries">
    <RoundRobinLike>
    </RoundRobinLike>
  </BehaviorTree>
"""
    # Recoveries: the clearing/spin/wait/backup round of Nav2, as a Fallback of retried steps.
    extra = extra.replace(
        "    <RoundRobinLike>\n    </RoundRobinLike>\n",
        """    <Sequence name="RecoveryRound">
      <Script code="retries += 1"/>
      <ReactiveFallback>
        <ScriptCondition name="ClearCostmaps" code="retries &gt; 3"/>
        <RetryUntilSuccessful num_attempts="2">
          <Script name="Spin" code="spun := 1.57"/>
        </RetryUntilSuccessful>
      </ReactiveFallback>
      <Sequence>
        <Script name="Wait" code="waited := 5"/>
        <Script name="BackUp" code="backed := 0.3"/>
      </Sequence>
    </Sequence>
""",
    )
    return doc(main, extra), None


def main():
    for name, (xml, nodes) in [
        ("wide_mixed", wide()),
        ("deep_decorators", deep()),
        ("scripts", scripts()),
        ("nav2_navigate", nav2()),
    ]:
        with open(os.path.join(HERE, name + ".xml"), "w") as f:
            f.write(xml)
        print(name, nodes if nodes else "")


if __name__ == "__main__":
    main()
