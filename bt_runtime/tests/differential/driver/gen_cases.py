#!/usr/bin/env python3
"""Writes the differential cases: for every case below, `<name>.xml` and `<name>.json` in
bt_runtime/tests/differential/, the JSON holding the run parameters (steps, sleep, preset
blackboard) and what BehaviorTree.CPP answered (`expected`, printed by bt_diff_driver).

usage: gen_cases.py <path to a built bt_diff_driver> [name-filter]

See README.md beside this file for how the driver was built.
"""

import json
import os
import subprocess
import sys

OUT = os.path.normpath(os.path.join(os.path.dirname(__file__), ".."))

CASES = []


def case(name, body, steps="ooooo", sleep_ms=0, preset=(), subtrees="", models="", raw=None):
    """One case: `body` is the Main tree's child; `subtrees` more <BehaviorTree>s; `raw` a whole
    document instead."""
    if raw is None:
        raw = (
            '<root BTCPP_format="4" main_tree_to_execute="Main">\n'
            f'  <BehaviorTree ID="Main">\n    {body}\n  </BehaviorTree>\n'
            + (f"  {subtrees}\n" if subtrees else "")
            + (f"  <TreeNodesModel>{models}</TreeNodesModel>\n" if models else "")
            + "</root>\n"
        )
    CASES.append(dict(name=name, xml=raw, steps=steps, sleep_ms=sleep_ms, preset=list(preset)))


def A(name, results):
    return f'<TestAction name="{name}" results="{results}"/>'


def C(name, results):
    return f'<TestCondition name="{name}" results="{results}"/>'


def W(name, results):
    return f'<WakeAction name="{name}" results="{results}"/>'


# ---------------------------------------------------------------------------------------------
# Controls
# ---------------------------------------------------------------------------------------------
case("sequence_all_success", f"<Sequence>{A('a', 'S')}{A('b', 'S')}</Sequence>", "oo")
case("sequence_resumes_running", f"<Sequence>{A('a', 'S')}{A('b', 'R,R,S')}{A('c', 'S')}</Sequence>")
case("sequence_failure_restarts", f"<Sequence>{A('a', 'S')}{A('b', 'F,S')}{A('c', 'S')}</Sequence>", "ooo")
case("sequence_skipped_children", '<Sequence><AlwaysSuccess _skipIf="true"/><AlwaysSuccess _skipIf="true"/></Sequence>', "oo")
case("sequence_some_skipped", '<Sequence><AlwaysSuccess _skipIf="true"/>' + A("a", "R,S") + "</Sequence>", "ooo")
case("sequence_with_memory_keeps_position",
     f"<SequenceWithMemory>{A('a', 'S')}{A('b', 'F,R,S')}{A('c', 'S')}</SequenceWithMemory>", "oooo")
case("sequence_with_memory_halt", f"<SequenceWithMemory>{A('a', 'S')}{A('b', 'R')}</SequenceWithMemory>", "ohoo")
case("async_sequence_yields", f"<AsyncSequence>{A('a', 'S')}{A('b', 'S')}{A('c', 'S')}</AsyncSequence>", "xxxxo")
case("async_sequence_tick_once", f"<AsyncSequence>{A('a', 'S')}{A('b', 'S')}{A('c', 'F')}</AsyncSequence>", "oo")
case("fallback_first_success", f"<Fallback>{A('a', 'F')}{A('b', 'S')}{A('c', 'S')}</Fallback>", "oo")
case("fallback_all_fail", f"<Fallback>{A('a', 'F')}{A('b', 'R,F')}</Fallback>", "ooo")
case("fallback_all_skipped", '<Fallback><AlwaysFailure _skipIf="true"/></Fallback>', "o")
case("async_fallback_yields", f"<AsyncFallback>{A('a', 'F')}{A('b', 'F')}{A('c', 'S')}</AsyncFallback>", "xxxo")
case("reactive_sequence_reticks_condition",
     f"<ReactiveSequence>{C('c', 'S,S,F,S')}{A('a', 'R,R,R,S')}</ReactiveSequence>", "ooooo")
case("reactive_sequence_halts_later_running",
     f"<ReactiveSequence>{C('c', 'S,F')}{A('a', 'S')}{A('b', 'R')}</ReactiveSequence>", "ooo")
case("reactive_sequence_two_async_children",
     f"<ReactiveSequence>{A('a', 'R,S')}{A('b', 'R,S')}</ReactiveSequence>", "oooo")
case("reactive_fallback_reticks",
     f"<ReactiveFallback>{C('c', 'F,F,S,F')}{A('a', 'R,R,R,F')}</ReactiveFallback>", "ooooo")
case("reactive_fallback_all_fail", f"<ReactiveFallback>{C('c', 'F')}{C('d', 'F')}</ReactiveFallback>", "oo")
case("parallel_default_thresholds", f"<Parallel>{A('a', 'R,S')}{A('b', 'R,R,S')}</Parallel>", "oooo")
case("parallel_success_count_1",
     f'<Parallel success_count="1">{A("a", "R,R,S")}{A("b", "R,S")}</Parallel>', "oooo")
case("parallel_failure_count_2",
     f'<Parallel failure_count="2">{A("a", "F")}{A("b", "R,F")}{A("c", "R")}</Parallel>', "ooo")
case("parallel_negative_counts",
     f'<Parallel success_count="-1" failure_count="-1">{A("a", "S")}{A("b", "R,F")}</Parallel>', "ooo")
case("parallel_impossible_threshold", f'<Parallel success_count="3">{A("a", "S")}{A("b", "S")}</Parallel>', "o")
case("parallel_all_max_failures",
     f'<ParallelAll max_failures="1">{A("a", "R,F")}{A("b", "R,R,S")}</ParallelAll>', "oooo")
case("parallel_all_success", f"<ParallelAll>{A('a', 'S')}{A('b', 'R,S')}</ParallelAll>", "ooo")
case("parallel_all_two_failures",
     f'<ParallelAll max_failures="2">{A("a", "F")}{A("b", "R,F")}{A("c", "S")}</ParallelAll>', "ooo")
case("if_then_else_then", f"<IfThenElse>{C('c', 'S')}{A('t', 'R,S')}{A('e', 'S')}</IfThenElse>", "ooo")
case("if_then_else_else", f"<IfThenElse>{C('c', 'F')}{A('t', 'S')}{A('e', 'R,F')}</IfThenElse>", "ooo")
case("if_then_no_else", f"<IfThenElse>{C('c', 'F')}{A('t', 'S')}</IfThenElse>", "oo")
case("if_then_else_running_condition", f"<IfThenElse>{A('c', 'R,S')}{A('t', 'S')}{A('e', 'S')}</IfThenElse>", "ooo")
case("while_do_else_loop", f"<WhileDoElse>{C('c', 'S,S,F')}{A('d', 'R,R,S')}{A('e', 'S')}</WhileDoElse>", "oooo")
case("while_do_else_switches_branch",
     f"<WhileDoElse>{C('c', 'S,F,S')}{A('d', 'R')}{A('e', 'R')}</WhileDoElse>", "ooo")
case("while_do_no_else", f"<WhileDoElse>{C('c', 'F')}{A('d', 'S')}</WhileDoElse>", "oo")
case("switch2_case_match",
     '<Sequence><Script code="v := 2"/><Switch2 variable="{v}" case_1="1" case_2="2">'
     + A("one", "S") + A("two", "S") + A("def", "S") + "</Switch2></Sequence>", "oo")
case("switch3_default",
     '<Sequence><Script code="v := &apos;zz&apos;"/><Switch3 variable="{v}" case_1="a" case_2="b" case_3="c">'
     + A("a", "S") + A("b", "S") + A("c", "S") + A("def", "F") + "</Switch3></Sequence>", "oo")
case("switch2_enum_case",
     '<Sequence><Script code="v := GREEN"/><Switch2 variable="{v}" case_1="RED" case_2="GREEN">'
     + A("red", "S") + A("green", "S") + A("def", "S") + "</Switch2></Sequence>", "o")
case("switch2_string_case",
     '<Sequence><Script code="v := &apos;b&apos;"/><Switch2 variable="{v}" case_1="a" case_2="b">'
     + A("a", "S") + A("b", "S") + A("def", "S") + "</Switch2></Sequence>", "o")
case("switch4_change_halts_running",
     '<Sequence><Script code="v := 0"/><ReactiveSequence><Script code="v := v + 1"/><Switch4 variable="{v}" case_1="1" case_2="2" case_3="3" case_4="4">'
     + A("c1", "R") + A("c2", "R") + A("c3", "S") + A("c4", "S") + A("def", "S") + "</Switch4></ReactiveSequence></Sequence>",
     "ooo")
case("switch5_double_case",
     '<Sequence><Script code="v := 2.5"/><Switch5 variable="{v}" case_1="1" case_2="2.5" case_3="3" case_4="4" case_5="5">'
     + A("c1", "S") + A("c2", "S") + A("c3", "S") + A("c4", "S") + A("c5", "S") + A("def", "S")
     + "</Switch5></Sequence>", "o")
case("switch6_last_case",
     '<Switch6 variable="6" case_1="1" case_2="2" case_3="3" case_4="4" case_5="5" case_6="6">'
     + "".join(A(f"c{i}", "S") for i in range(1, 7)) + A("def", "F") + "</Switch6>", "o")
case("try_catch_success", f"<TryCatch>{A('a', 'S')}{A('b', 'R,S')}{A('catch', 'S')}</TryCatch>", "ooo")
case("try_catch_failure_runs_catch", f"<TryCatch>{A('a', 'S')}{A('b', 'F')}{A('catch', 'R,S')}</TryCatch>", "ooo")
case("try_catch_halt", f"<TryCatch>{A('a', 'R')}{A('catch', 'S')}</TryCatch>", "oho")
case("try_catch_on_halt", f'<TryCatch catch_on_halt="true">{A("a", "R")}{A("catch", "S")}</TryCatch>', "oho")

# ---------------------------------------------------------------------------------------------
# Decorators
# ---------------------------------------------------------------------------------------------
case("inverter", f"<Sequence><Inverter>{A('a', 'F')}</Inverter><Inverter>{A('b', 'R,S')}</Inverter></Sequence>", "ooo")
case("force_success", f"<ForceSuccess>{A('a', 'R,F')}</ForceSuccess>", "ooo")
case("force_failure", f"<ForceFailure>{A('a', 'R,S')}</ForceFailure>", "ooo")
case("force_success_skipped", '<ForceSuccess><AlwaysFailure _skipIf="true"/></ForceSuccess>', "o")
case("keep_running_until_failure", f"<KeepRunningUntilFailure>{A('a', 'S,S,R,F')}</KeepRunningUntilFailure>", "ooooo")
case("repeat_three_tick_once", f'<Repeat num_cycles="3">{A("a", "S")}</Repeat>', "oo")
case("repeat_three_exactly_once", f'<Repeat num_cycles="3">{A("a", "S")}</Repeat>', "xxxxx")
case("repeat_running_child", f'<Repeat num_cycles="2">{A("a", "R,S,R,S")}</Repeat>', "ooooo")
case("repeat_child_fails", f'<Repeat num_cycles="5">{A("a", "S,F")}</Repeat>', "ooo")
case("repeat_zero", f'<Repeat num_cycles="0">{A("a", "S")}</Repeat>', "oo")
case("repeat_forever_exactly_once", f'<Repeat num_cycles="-1">{A("a", "S")}</Repeat>', "xxxxxx")
case("repeat_blackboard_cycles",
     '<Sequence><Script code="n := 2; k := 0"/><Repeat num_cycles="{n}"><Script code="k += 1"/></Repeat></Sequence>', "oo")
case("repeat_inside_reactive_sequence",
     f'<ReactiveSequence>{C("c", "S,S,F,S")}<Repeat num_cycles="3">{A("a", "S")}</Repeat></ReactiveSequence>', "ooo")
case("repeat_skipped_child", '<Repeat num_cycles="3"><AlwaysSuccess _skipIf="true"/></Repeat>', "oo")
case("retry_until_success", f'<RetryUntilSuccessful num_attempts="3">{A("a", "F,F,S")}</RetryUntilSuccessful>', "oo")
case("retry_exhausted", f'<RetryUntilSuccessful num_attempts="2">{A("a", "F")}</RetryUntilSuccessful>', "oo")
case("retry_exactly_once", f'<RetryUntilSuccessful num_attempts="3">{A("a", "F,F,S")}</RetryUntilSuccessful>', "xxxx")
case("retry_running", f'<RetryUntilSuccessful num_attempts="3">{A("a", "R,F,R,S")}</RetryUntilSuccessful>', "ooooo")
case("retry_forever_exactly_once", f'<RetryUntilSuccessful num_attempts="-1">{A("a", "F")}</RetryUntilSuccessful>', "xxxxx")
case("retry_in_reactive_fallback",
     f'<ReactiveFallback>{C("c", "F,F,S")}<RetryUntilSuccessful num_attempts="4">{A("a", "F")}</RetryUntilSuccessful></ReactiveFallback>',
     "ooo")
case("run_once_then_skip", f"<Sequence><RunOnce>{A('a', 'R,S')}</RunOnce>{A('b', 'S')}</Sequence>", "oooo")
case("run_once_keep_result", f'<RunOnce then_skip="false">{A("a", "F")}</RunOnce>', "ooo")
case("precondition_true", f'<Precondition if="x == 1" else="FAILURE">{A("a", "R,S")}</Precondition>', "ooo",
     preset=["x=int:1"])
case("precondition_false_else", f'<Precondition if="x == 2" else="SUCCESS">{A("a", "S")}</Precondition>', "oo",
     preset=["x=int:1"])
case("precondition_changes_while_running",
     f'<Sequence><Script code="x := x + 1"/><Precondition if="x &lt; 3" else="FAILURE">{A("a", "R")}</Precondition></Sequence>',
     "oooo", preset=["x=int:0"])
case("precondition_reactive",
     f'<ReactiveSequence><Script code="x := x + 1"/><Precondition if="x &lt; 3" else="SKIPPED">{A("a", "R")}</Precondition></ReactiveSequence>',
     "oooo", preset=["x=int:0"])
case("skip_unless_updated",
     '<Sequence><Script code="n := n + 1" _skipIf="n &gt; 1"/><SkipUnlessUpdated entry="n">'
     + A("a", "S") + "</SkipUnlessUpdated></Sequence>", "oooo", preset=["n=int:0"])
case("wait_value_update",
     '<ReactiveSequence><Script code="t := t + 1"/><Script code="v := 7" _skipIf="t != 3"/><WaitValueUpdate entry="v">'
     + A("a", "S") + "</WaitValueUpdate></ReactiveSequence>", "ooooo", preset=["t=int:0", "v=int:0"])
case("was_entry_updated",
     '<Sequence><Script code="k := k + 1" _skipIf="k &gt; 0"/><Fallback><WasEntryUpdated entry="k"/><Script code="seen := 0"/></Fallback></Sequence>',
     "ooo", preset=["k=int:0"])
case("loop_int_literal", '<LoopInt queue="1;2;3" value="{v}"><Script code="s := s + v"/></LoopInt>', "ooooo",
     preset=["s=int:0"])
case("loop_double_literal", '<LoopDouble queue="0.5;1.5" value="{v}"><Script code="s := s + v"/></LoopDouble>', "oooo",
     preset=["s=double:0"])
case("loop_string_literal", '<LoopString queue="a;b c;d" value="{v}"><Script code="s := s .. v"/></LoopString>', "ooooo",
     preset=["s=string:"])
case("loop_bool_literal", '<LoopBool queue="true;false" value="{v}"><AlwaysSuccess/></LoopBool>', "ooo")
case("loop_if_empty_failure", '<LoopInt queue="" if_empty="FAILURE" value="{v}"><AlwaysSuccess/></LoopInt>', "oo")
case("loop_if_empty_skipped", '<LoopInt queue="4" if_empty="SKIPPED" value="{v}"><AlwaysSuccess/></LoopInt>', "oooo")
case("loop_child_fails", '<LoopInt queue="1;2;3" value="{v}"><ScriptCondition code="v != 2"/></LoopInt>', "oooo")
case("loop_child_running", f'<LoopInt queue="1;2" value="{{v}}">{A("a", "R,S")}</LoopInt>', "ooooo")
case("loop_string_entry_queue",
     '<Sequence><SetBlackboard value="7;8" output_key="q"/><LoopInt queue="{q}" value="{v}"><AlwaysSuccess/></LoopInt></Sequence>',
     "oooo")
case("loop_unset_entry", '<LoopInt queue="{nothing}" value="{v}"><AlwaysSuccess/></LoopInt>', "o")
case("loop_two_types_one_entry",
     '<Sequence><SetBlackboard value="1;2" output_key="q"/><LoopInt queue="{q}" value="{a}"><AlwaysSuccess/></LoopInt>'
     '<LoopDouble queue="{q}" value="{b}"><AlwaysSuccess/></LoopDouble></Sequence>', "oooooo")
case("delay_then_child", f'<Delay delay_msec="30">{A("a", "S")}</Delay>', "w", sleep_ms=5)
case("delay_halted", f'<Delay delay_msec="200">{A("a", "S")}</Delay>', "oho")
case("timeout_expires", f'<Timeout msec="30">{A("a", "R")}</Timeout>', "w", sleep_ms=5)
case("timeout_child_finishes", f'<Timeout msec="5000">{A("a", "R,R,S")}</Timeout>', "w", sleep_ms=1)
case("timeout_sync_child", f'<Timeout msec="5000">{A("a", "S")}</Timeout>', "oo")
case("sleep_node", '<Sequence><Sleep msec="20"/><Script code="done := true"/></Sequence>', "w", sleep_ms=5)
case("sleep_zero", '<Sequence><Sleep msec="0"/><Script code="done := true"/></Sequence>', "w", sleep_ms=1)
case("sleep_halted", '<Sleep msec="500"/>', "oho")

# ---------------------------------------------------------------------------------------------
# Actions
# ---------------------------------------------------------------------------------------------
case("always_success_failure", "<Fallback><AlwaysFailure/><AlwaysSuccess/></Fallback>", "o")
case("set_blackboard_literal", '<SetBlackboard value="42" output_key="x"/>', "o")
case("set_blackboard_braced_key", '<SetBlackboard value="hello" output_key="{x}"/>', "o")
case("set_blackboard_copy_entry",
     '<Sequence><Script code="a := 3.5"/><SetBlackboard value="{a}" output_key="b"/></Sequence>', "o")
case("set_blackboard_into_typed",
     '<Sequence><CopyInt in="5" out="{x}"/><SetBlackboard value="12" output_key="x"/><CopyInt in="{x}" out="{y}"/></Sequence>', "o")
case("set_blackboard_from_empty_entry",
     '<Sequence><CopyInt in="5" out="{x}" _skipIf="true"/><SetBlackboard value="{x}" output_key="y"/></Sequence>', "o")
case("set_blackboard_from_missing_entry", '<SetBlackboard value="{nothing}" output_key="y"/>', "o")
case("set_blackboard_string_into_script_entry",
     '<Sequence><Script code="x := 3"/><SetBlackboard value="hello" output_key="x"/></Sequence>', "o")
case("set_blackboard_number_string_into_script_entry",
     '<Sequence><Script code="x := 3"/><SetBlackboard value="17" output_key="x"/></Sequence>', "o")
case("set_blackboard_literal_then_copy",
     '<Sequence><SetBlackboard value="42" output_key="k"/><SetBlackboard value="{k}" output_key="copy"/>'
     '<UnsetBlackboard key="k"/></Sequence>', "o")
case("unset_blackboard", '<Sequence><Script code="x := 1"/><UnsetBlackboard key="x"/></Sequence>', "o")
case("unset_then_read",
     '<Sequence><Script code="x := 1"/><UnsetBlackboard key="x"/><ScriptCondition code="x == 1"/></Sequence>', "o")
case("script_condition_true_false",
     '<Sequence><ScriptCondition code="1 &lt; 2"/><Fallback><ScriptCondition code="2 &lt; 1"/><Script code="r := 5"/></Fallback></Sequence>', "o")
case("script_condition_non_bool", '<ScriptCondition code="2"/>', "o")
case("script_condition_string", "<ScriptCondition code=\"'true'\"/>", "o")
case("script_condition_number_one", '<ScriptCondition code="x := 1"/>', "o")
case("script_missing_entry", '<Script code="y := nothing + 1"/>', "o")
case("script_syntax_error", '<Script code="x := := 1"/>', "o")

# ---------------------------------------------------------------------------------------------
# Pre/post conditions
# ---------------------------------------------------------------------------------------------
case("pre_failure_if", f'<Sequence>{A("a", "S")}<AlwaysSuccess _failureIf="x == 1"/></Sequence>', "o", preset=["x=int:1"])
case("pre_success_if", '<AlwaysFailure _successIf="x == 1"/>', "o", preset=["x=int:1"])
case("pre_skip_if", f'<Sequence>{A("a", "S")}<AlwaysFailure _skipIf="x == 1"/></Sequence>', "o", preset=["x=int:1"])
case("pre_order", '<AlwaysSuccess _failureIf="true" _successIf="true" _skipIf="true"/>', "o")
case("pre_while_false", '<AlwaysSuccess _while="false"/>', "o")
case("pre_while_halts_running",
     f'<ReactiveSequence><Script code="x := x + 1"/><Sequence _while="x &lt; 3">{A("a", "R")}</Sequence></ReactiveSequence>',
     "oooo", preset=["x=int:0"])
case("pre_only_checked_when_idle",
     f'<ReactiveSequence><Script code="x := x + 1"/>{A("a", "R,R,S").replace("/>", " _skipIf=&quot;x &gt; 1&quot;/>")}</ReactiveSequence>',
     "oooo", preset=["x=int:0"])
case("post_on_success_failure",
     '<Sequence><AlwaysSuccess _onSuccess="s := 1" _onFailure="f := 1"/><ForceSuccess><AlwaysFailure _onSuccess="s2 := 1" _onFailure="f2 := 1"/></ForceSuccess></Sequence>', "o")
case("post_post_always", '<Fallback><AlwaysFailure _post="p := 1"/><AlwaysSuccess _post="q := 2"/></Fallback>', "o")
case("post_on_halted",
     f'<ReactiveSequence>{C("c", "S,F")}<Sequence _onHalted="h := 1" _post="p := 1">{A("a", "R")}</Sequence></ReactiveSequence>', "oo")
case("post_not_on_skip", '<AlwaysSuccess _skipIf="true" _post="p := 1"/>', "o")
case("post_with_success_if", '<AlwaysFailure _successIf="true" _onSuccess="s := 1" _post="p := 2"/>', "o")
case("post_on_running", f'<Sequence _post="p := p + 1">{A("a", "R,S")}</Sequence>', "oo", preset=["p=int:0"])
case("post_on_halt_tree", f'<Sequence _onHalted="h := 1">{A("a", "R")}</Sequence>', "oh")

# ---------------------------------------------------------------------------------------------
# Scripting: operators, types and formatting
# ---------------------------------------------------------------------------------------------
SCRIPTS = [
    ("add_int", "x := 2 + 3"),
    ("add_double", "x := 2 + 0.5"),
    ("sub_int", "x := 2 - 5"),
    ("mul_int", "x := 4 * 3"),
    ("mul_double", "x := 1.5 * 2"),
    ("div_int", "x := 7 / 2"),
    ("div_exact", "x := 8 / 2"),
    ("div_by_zero", "x := 1 / 0"),
    ("div_neg_by_zero", "x := -1 / 0"),
    ("div_zero_by_zero", "x := 0 / 0"),
    ("unary_minus", "y := 3; x := -y"),
    ("not_op", "x := !true"),
    ("not_number", "x := !0"),
    ("bit_and", "x := 6 &amp; 3"),
    ("bit_or", "x := 6 | 3"),
    ("bit_xor", "x := 6 ^ 3"),
    ("bit_not", "x := ~5"),
    ("bit_and_double", "x := 6.0 &amp; 3"),
    ("logic_and", "x := true &amp;&amp; false"),
    ("logic_or", "x := false || true"),
    ("logic_and_numbers", "x := 1 &amp;&amp; 1"),
    ("logic_and_two", "x := 2 &amp;&amp; 1"),
    ("eq_int", "x := 3 == 3"),
    ("ne_int", "x := 3 != 3"),
    ("lt", "x := 2 &lt; 3"),
    ("le", "x := 3 &lt;= 3"),
    ("gt", "x := 2 &gt; 3"),
    ("ge", "x := 3 &gt;= 4"),
    ("eq_double_epsilon", "x := 0.1 + 0.2 == 0.3"),
    ("eq_string", "x := 'abc' == 'abc'"),
    ("lt_string", "x := 'abc' &lt; 'abd'"),
    ("eq_string_number", "x := '3' == 3"),
    ("eq_string_bad_number", "x := 'abc' == 3"),
    ("eq_bool_number", "x := true == 1"),
    ("chained_comparison", "x := 1 &lt; 2 &lt; 3"),
    ("ternary_true", "x := 1 &lt; 2 ? 10 : 20"),
    ("ternary_false", "x := 2 &lt; 1 ? 'a' : 'b'"),
    ("concat_strings", "x := 'ab' .. 'cd'"),
    ("concat_string_int", "x := 'n=' .. 3"),
    ("concat_string_double", "x := 'pi=' .. 3.5"),
    ("concat_int_int", "x := 1 .. 2"),
    ("plus_strings", "x := 'ab' + 'cd'"),
    ("plus_string_double", "x := 'pi=' + 3.5"),
    ("plus_string_int", "x := 'n=' + 3"),
    ("assign_existing", "y := 1; y = 5; x := y"),
    ("assign_missing", "y = 5"),
    ("compound_add", "x := 5; x += 2"),
    ("compound_sub", "x := 5; x -= 7"),
    ("compound_mul", "x := 5; x *= 1.5"),
    ("compound_div_int", "x := 5; x /= 2"),
    ("compound_div_double", "x := 5.0; x /= 2"),
    ("compound_add_string", "x := 'a'; x += 'b'"),
    ("compound_missing", "x += 1"),
    ("assign_keeps_int_type", "x := 5; x = 2.5"),
    ("assign_int_integral_double", "x := 5; x = 2.0"),
    ("assign_string_to_int_entry", "x := 5; x = '7'"),
    ("assign_bad_string_to_int_entry", "x := 5; x = 'abc'"),
    ("assign_int_to_string_entry", "x := 'a'; x = 5"),
    ("assign_bool", "x := true"),
    ("assign_bool_to_int_entry", "x := 5; x = true"),
    ("redefine_with_create", "x := 5; x := 'now a string'"),
    ("hex_literal", "x := 0x1F"),
    ("double_exponent", "x := 1e3"),
    ("double_formats", "x := 'a' .. 0.1 .. ',' .. 1e20 .. ',' .. 2.0"),
    ("int_overflow_add", "x := 9223372036854775807 + 1"),
    ("int_mul_large", "x := 3037000500 * 3037000500"),
    ("precedence", "x := 2 + 3 * 4 - 6 / 3"),
    ("parentheses", "x := (2 + 3) * 4"),
    ("enum_value", "x := BLUE"),
    ("enum_compare", "c := GREEN; x := c == GREEN"),
    ("string_escape_quotes", "x := 'it''s'"),
    ("multiple_statements_result", "a := 1; b := a + 1; x := a + b"),
    ("comparison_result_in_arith", "x := (1 &lt; 2) + 1"),
    ("not_comparison", "x := !(1 &lt; 2)"),
    ("negative_double", "x := -2.5 * 2"),
    ("unary_minus_string", "x := -'a'"),
    ("empty_entry_in_expression", "x := 1"),
    ("bool_arith", "x := true + true"),
    ("string_compare_ne", "x := 'a' != 'b'"),
    ("compare_ge_doubles", "x := 2.5 &gt;= 2.5"),
    ("assign_from_comparison_to_bool_entry", "b := true; b = 1 &lt; 2"),
    ("assign_comparison_to_int_entry", "i := 5; i = 1 &lt; 2"),
    ("ternary_string_condition", "x := 'true' ? 1 : 2"),
    ("concat_bool", "x := 'b=' .. true"),
    ("huge_double", "x := 1e300 * 1e300"),
    ("int_to_double_compare", "x := 3 == 3.0"),
    ("unicode_string", "x := 'héllo' .. '✓'"),
]
for n, code in SCRIPTS:
    case(f"script_{n}", f'<Script code="{code}"/>', "o")
case("script_empty_entry_operand",
     '<Sequence><CopyInt in="1" out="{e}" _skipIf="true"/><Script code="x := e + 1"/></Sequence>', "o")
case("script_reads_port_typed_entry",
     '<Sequence><CopyDouble in="2.5" out="{d}"/><CopyInt in="4" out="{i}"/><Script code="x := d * i; y := i / 2"/></Sequence>', "o")
case("script_writes_port_typed_int",
     '<Sequence><CopyInt in="4" out="{i}"/><Script code="i = 9"/><CopyInt in="{i}" out="{j}"/></Sequence>', "o")
case("script_writes_double_into_int_port_entry",
     '<Sequence><CopyInt in="4" out="{i}"/><Script code="i = 2.5"/></Sequence>', "o")
case("script_string_into_int_port_entry",
     '<Sequence><CopyInt in="4" out="{i}"/><Script code="i = \'12\'"/><CopyInt in="{i}" out="{j}"/></Sequence>', "o")
case("script_create_on_port_declared_entry",
     '<Sequence><Script code="s := 5"/><CopyString in="{s}" out="{t}"/></Sequence>', "o")
case("script_condition_on_string_entry",
     '<Sequence><SetBlackboard value="7" output_key="s"/><ScriptCondition code="s == 7"/></Sequence>', "o")
case("script_string_entry_arith",
     '<Sequence><SetBlackboard value="7" output_key="s"/><Script code="x := s + 1"/></Sequence>', "o")
case("script_root_blackboard_at",
     '<Sequence><Script code="@g := 3"/><SubTree ID="Sub"/></Sequence>',
     subtrees='<BehaviorTree ID="Sub"><Script code="@g += 1; local := @g"/></BehaviorTree>', steps="o")

# ---------------------------------------------------------------------------------------------
# Ports and conversions
# ---------------------------------------------------------------------------------------------
PORTS = [
    ("int_literal", '<CopyInt in="42" out="{x}"/>'),
    ("int_negative", '<CopyInt in="-7" out="{x}"/>'),
    ("int_spaces", '<CopyInt in=" 42 " out="{x}"/>'),
    ("int_bad", '<CopyInt in="4.5" out="{x}"/>'),
    ("int_hex", '<CopyInt in="0x10" out="{x}"/>'),
    ("uint_negative", '<CopyUInt in="-1" out="{x}"/>'),
    ("uint_literal", '<CopyUInt in="7" out="{x}"/>'),
    ("int64_big", '<CopyInt64 in="9000000000" out="{x}"/>'),
    ("double_literal", '<CopyDouble in="2.25" out="{x}"/>'),
    ("double_exponent", '<CopyDouble in="1e-3" out="{x}"/>'),
    ("double_int_literal", '<CopyDouble in="3" out="{x}"/>'),
    ("double_bad", '<CopyDouble in="abc" out="{x}"/>'),
    ("bool_true", '<CopyBool in="true" out="{x}"/>'),
    ("bool_one", '<CopyBool in="1" out="{x}"/>'),
    ("bool_upper", '<CopyBool in="TRUE" out="{x}"/>'),
    ("bool_bad", '<CopyBool in="yes" out="{x}"/>'),
    ("string_literal", '<CopyString in="hello world" out="{x}"/>'),
    ("status_literal", '<CopyStatus in="RUNNING" out="{x}"/>'),
    ("status_bad", '<CopyStatus in="DONE" out="{x}"/>'),
    ("int_from_string_entry", '<Sequence><SetBlackboard value="12" output_key="s"/><CopyInt in="{s}" out="{x}"/></Sequence>'),
    ("double_from_int_entry", '<Sequence><CopyInt in="3" out="{i}"/><CopyDouble in="{i}" out="{x}"/></Sequence>'),
    ("int_from_script_double", '<Sequence><Script code="d := 2.0"/><CopyInt in="{d}" out="{x}"/></Sequence>'),
    ("int_from_script_fraction", '<Sequence><Script code="d := 2.5"/><CopyInt in="{d}" out="{x}"/></Sequence>'),
    ("string_from_int_entry", '<Sequence><CopyInt in="3" out="{i}"/><CopyString in="{i}" out="{x}"/></Sequence>'),
    ("string_from_script_int", '<Sequence><Script code="i := 3"/><CopyString in="{i}" out="{x}"/></Sequence>'),
    ("bool_from_script_comparison", '<Sequence><Script code="b := 1 &lt; 2"/><CopyBool in="{b}" out="{x}"/></Sequence>'),
    ("uint_from_negative_script", '<Sequence><Script code="n := -3"/><CopyUInt in="{n}" out="{x}"/></Sequence>'),
    ("missing_entry_input", '<CopyInt in="{nothing}" out="{x}"/>'),
    ("default_key_same_name", '<Sequence><Script code="in := 5"/><CopyInt in="{=}" out="{x}"/></Sequence>'),
    ("output_to_existing_script_entry", '<Sequence><Script code="x := 1"/><CopyInt in="5" out="{x}"/></Sequence>'),
    ("type_mismatch_at_load", '<Sequence><CopyInt in="5" out="{x}"/><CopyString in="{x}" out="{y}"/><CopyDouble in="{x}" out="{z}"/></Sequence>'),
    ("string_port_accepts_any_entry", '<Sequence><CopyString in="abc" out="{x}"/><CopyString in="{x}" out="{y}"/></Sequence>'),
    ("int_into_string_typed_entry", '<Sequence><CopyString in="abc" out="{x}"/><CopyInt in="5" out="{x}"/></Sequence>'),
    ("status_from_string_entry", '<Sequence><SetBlackboard value="FAILURE" output_key="s"/><CopyStatus in="{s}" out="{x}"/></Sequence>'),
]
for n, body in PORTS:
    case(f"port_{n}", body, "o")
case("port_preset_int_read_as_double", '<CopyDouble in="{v}" out="{x}"/>', "o", preset=["v=int:4"])
case("port_preset_string_read_as_int", '<CopyInt in="{v}" out="{x}"/>', "o", preset=["v=string:17"])
case("port_preset_double_read_as_int", '<CopyInt in="{v}" out="{x}"/>', "o", preset=["v=double:3"])

# ---------------------------------------------------------------------------------------------
# SubTrees and remapping
# ---------------------------------------------------------------------------------------------
SUB = '<BehaviorTree ID="Sub"><Sequence><CopyInt in="{a}" out="{b}"/><Script code="c := 1"/></Sequence></BehaviorTree>'
case("subtree_remap_in_out", '<Sequence><Script code="x := 5"/><SubTree ID="Sub" a="{x}" b="{y}"/></Sequence>',
     subtrees=SUB, steps="o")
case("subtree_literal_int", '<SubTree ID="Sub" a="7" b="{y}"/>', subtrees=SUB, steps="o")
case("subtree_literal_double",
     '<SubTree ID="Sub" a="2.5"/>',
     subtrees='<BehaviorTree ID="Sub"><Script code="r := a * 2"/></BehaviorTree>', steps="o")
case("subtree_literal_string",
     '<SubTree ID="Sub" a="hello"/>',
     subtrees='<BehaviorTree ID="Sub"><Script code="r := a .. \'!\'"/></BehaviorTree>', steps="o")
case("subtree_autoremap", '<Sequence><Script code="a := 3"/><SubTree ID="Sub" _autoremap="true"/></Sequence>',
     subtrees=SUB, steps="o")
case("subtree_autoremap_private_key",
     '<Sequence><Script code="_p := 3; q := 4"/><SubTree ID="Sub" _autoremap="true"/></Sequence>',
     subtrees='<BehaviorTree ID="Sub"><Script code="_p := 9; q := q + 1"/></BehaviorTree>', steps="o")
case("subtree_isolated", '<Sequence><Script code="a := 3"/><SubTree ID="Sub"/></Sequence>', subtrees=SUB, steps="o")
case("subtree_autoremap_and_explicit",
     '<Sequence><Script code="x := 5; a := 1"/><SubTree ID="Sub" _autoremap="true" a="{x}"/></Sequence>',
     subtrees=SUB, steps="o")
case("subtree_at_key_port", '<Sequence><Script code="g := 11"/><SubTree ID="Sub" a="{@g}" b="{@h}"/></Sequence>',
     subtrees=SUB, steps="o")
case("subtree_at_key_nested",
     '<Sequence><Script code="g := 1"/><SubTree ID="Mid"/></Sequence>',
     subtrees='<BehaviorTree ID="Mid"><SubTree ID="Leaf"/></BehaviorTree>'
     '<BehaviorTree ID="Leaf"><Sequence><CopyInt in="{@g}" out="{@out}"/><Script code="@g += 1"/></Sequence></BehaviorTree>',
     steps="oo")
case("subtree_default_remap_equals", '<Sequence><Script code="a := 2"/><SubTree ID="Sub" a="{=}" b="{=}"/></Sequence>',
     subtrees=SUB, steps="o")
case("subtree_nested_remap",
     '<Sequence><Script code="x := 4"/><SubTree ID="Mid" m="{x}" r="{res}"/></Sequence>',
     subtrees='<BehaviorTree ID="Mid"><SubTree ID="Sub" a="{m}" b="{r}"/></BehaviorTree>' + SUB, steps="o")
case("subtree_named_paths",
     f'<Sequence><SubTree ID="S" name="first"/><SubTree ID="S" name="second"/></Sequence>',
     subtrees=f'<BehaviorTree ID="S">{A("act", "R,S")}</BehaviorTree>', steps="ooo")
case("subtree_unnamed_paths",
     '<Sequence><SubTree ID="S"/><SubTree ID="S"/></Sequence>',
     subtrees=f'<BehaviorTree ID="S">{A("act", "S")}</BehaviorTree>', steps="o")
case("subtree_halted",
     f'<ReactiveSequence>{C("c", "S,F")}<SubTree ID="S"/></ReactiveSequence>',
     subtrees=f'<BehaviorTree ID="S"><Sequence>{A("act", "R")}</Sequence></BehaviorTree>', steps="oo")
case("subtree_precondition", '<SubTree ID="S" _skipIf="true"/>',
     subtrees=f'<BehaviorTree ID="S">{A("act", "S")}</BehaviorTree>', steps="o")
case("subtree_model_default",
     '<SubTree ID="Sub" b="{y}"/>', subtrees=SUB,
     models='<SubTree ID="Sub"><input_port name="a" default="9"/><output_port name="b"/></SubTree>', steps="o")
case("subtree_literal_int_into_string_port",
     '<SubTree ID="S" a="42"/>',
     subtrees='<BehaviorTree ID="S"><CopyString in="{a}" out="{r}"/></BehaviorTree>', steps="o")
case("subtree_output_to_parent_typed",
     '<Sequence><CopyInt in="1" out="{y}"/><SubTree ID="S" v="{y}"/><CopyInt in="{y}" out="{z}"/></Sequence>',
     subtrees='<BehaviorTree ID="S"><Script code="v = 8"/></BehaviorTree>', steps="o")

# ---------------------------------------------------------------------------------------------
# Wake-up (emitWakeUpSignal) and tick options
# ---------------------------------------------------------------------------------------------
case("wake_reactive_sequence_tick_once", f'<ReactiveSequence>{C("c", "S,S,F")}{W("w", "R,S")}</ReactiveSequence>', "ooo")
case("wake_reactive_sequence_exactly_once", f'<ReactiveSequence>{C("c", "S,S,F")}{W("w", "R,S")}</ReactiveSequence>', "xxx")
case("wake_sequence_tick_once", f'<Sequence>{W("w", "R,R,S")}{A("a", "S")}</Sequence>', "oo")
case("wake_fallback_tick_once", f'<ReactiveFallback>{C("c", "F")}{W("w", "R,F")}</ReactiveFallback>', "oo")
case("wake_tick_while_running", f'<Sequence>{W("w", "R,R,S")}{A("a", "R,S")}</Sequence>', "w", sleep_ms=1)
case("wake_then_plain_running", f'<Sequence>{W("w", "R,S")}{A("a", "R,R,S")}</Sequence>', "ooooo")
case("tick_while_running_plain", f'<Sequence>{A("a", "R,R,S")}{A("b", "S")}</Sequence>', "ww", sleep_ms=1)
case("exactly_once_plain", f'<Sequence>{A("a", "R,S")}{A("b", "S")}</Sequence>', "xxx")
case("halt_between_ticks", f'<Sequence>{A("a", "R")}{A("b", "S")}</Sequence>', "ohoh")
case("halt_idle_tree", f'<Sequence>{A("a", "S")}</Sequence>', "ho")

# ---------------------------------------------------------------------------------------------
# Loading
# ---------------------------------------------------------------------------------------------
case("load_v3_explicit_action", '<Action ID="AlwaysSuccess"/>', "o")
case("load_unknown_node", "<NoSuchNode/>", "o")
case("load_missing_required_port", "<Repeat><AlwaysSuccess/></Repeat>", "o")
case("load_decorator_two_children", "<Inverter><AlwaysSuccess/><AlwaysSuccess/></Inverter>", "o")
case("load_bad_port_name", '<AlwaysSuccess foo="1"/>', "o")
case("load_output_literal", '<CopyInt in="1" out="literal"/>', "o")
case("load_main_tree_implicit",
     None, "o", raw='<root BTCPP_format="4"><BehaviorTree ID="Only"><AlwaysSuccess/></BehaviorTree></root>\n')
case("load_subtree_missing", '<SubTree ID="Nope"/>', "o")
case("load_script_parse_error_at_load", '<Script code="x := (1"/>', "o")
case("load_precondition_script_error", '<AlwaysSuccess _skipIf="1 +"/>', "o")
case("load_bad_literal_int", '<Repeat num_cycles="abc"><AlwaysSuccess/></Repeat>', "o")
case("load_control_no_children", "<Sequence/>", "o")


def run(driver, c):
    xml_path = os.path.join(OUT, c["name"] + ".xml")
    with open(xml_path, "w") as f:
        f.write(c["xml"])
    cmd = [driver, xml_path, c["steps"], str(c["sleep_ms"])] + c["preset"]
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    if out.returncode != 0:
        raise SystemExit(f"{c['name']}: driver failed: {out.stderr}")
    expected = json.loads(out.stdout.strip().splitlines()[-1])
    doc = {
        "steps": c["steps"],
        "sleep_ms": c["sleep_ms"],
        "preset": c["preset"],
        "expected": expected,
    }
    with open(os.path.join(OUT, c["name"] + ".json"), "w") as f:
        f.write(dump(doc) + "\n")


def dump(doc):
    """JSON with one line per step, transition, blackboard scope and counter (readable diffs)."""
    c = lambda v: json.dumps(v, ensure_ascii=False)
    exp = doc["expected"]
    lines = ["{"]
    for k in ("steps", "sleep_ms", "preset"):
        lines.append(f'  "{k}": {c(doc[k])},')
    if "load_error" in exp:
        lines.append(f'  "expected": {{"load_error": {c(exp["load_error"])}}}')
        return "\n".join(lines + ["}"])
    lines.append('  "expected": {')
    lines.append('    "steps": [\n' + ",\n".join("      " + c(s) for s in exp["steps"]) + "\n    ],")
    lines.append('    "transitions": [' + (
        "\n" + ",\n".join("      " + c(t) for t in exp["transitions"]) + "\n    " if exp["transitions"] else "") + "],")
    bbs = exp["blackboards"]
    lines.append('    "blackboards": {' + (
        "\n" + ",\n".join(f"      {c(k)}: {c(v)}" for k, v in bbs.items()) + "\n    " if bbs else "") + "},")
    lines.append(f'    "counters": {c(exp["counters"])}')
    lines.append("  }")
    return "\n".join(lines + ["}"])


def main():
    driver = sys.argv[1]
    flt = sys.argv[2] if len(sys.argv) > 2 else ""
    names = set()
    for c in CASES:
        if c["name"] in names:
            raise SystemExit(f"duplicate case {c['name']}")
        names.add(c["name"])
        if flt in c["name"]:
            run(driver, c)
    print(f"{len(CASES)} cases")


if __name__ == "__main__":
    main()
