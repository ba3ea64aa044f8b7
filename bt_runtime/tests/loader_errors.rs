//! The loader reports every error of a file, located, and never panics on malformed XML.

use bt_runtime::{Factory, NodeStatus, Severity};

fn errors_of(xml: &str) -> Vec<String> {
    let f = Factory::new();
    match f.load_str(xml, "t.xml") {
        Ok(p) => p.errors().iter().map(|d| d.to_string()).collect(),
        Err(e) => e.errors.iter().map(|d| d.to_string()).collect(),
    }
}

const BAD: &str = r#"<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <Sequense/>
      <Repeat num_cycle="3">
        <AlwaysSuccess/>
      </Repeat>
      <Repeat num_cycles="abc"><AlwaysSuccess/></Repeat>
      <Inverter/>
      <Script code="x := 1 +"/>
      <SubTree ID="Nope"/>
      <AlwaysSuccess _skipIf="x =="/>
      <Timeout><AlwaysSuccess/></Timeout>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
  <BehaviorTree ID="B"><Sequence><SubTree ID="A"/></Sequence></BehaviorTree>
</root>"#;

#[test]
fn every_error_is_reported_with_its_position() {
    let errs = errors_of(BAD);
    for e in &errs {
        println!("{e}");
    }
    let expect = [
        "t.xml:4:7: unknown node `Sequense`; did you mean `Sequence`?",
        "t.xml:5:15: `Repeat` has no port `num_cycle`; did you mean `num_cycles`?",
        "t.xml:5:7: `Repeat` is missing its required port `num_cycles`",
        "t.xml:8:27: bad value `abc` for port `num_cycles` of `Repeat` (type int)",
        "t.xml:9:7: `Inverter` (Decorator) takes exactly 1 child, found 0",
        "t.xml:10:29: bad script in port `code` of `Script`",
        "t.xml:11:7: SubTree `Nope` does not exist",
        "t.xml:12:35: bad script in `_skipIf`",
        "t.xml:13:7: `Timeout` is missing its required port `msec`",
        "SubTree `A` includes itself (A -> B -> A)",
    ];
    for want in expect {
        assert!(errs.iter().any(|e| e.contains(want)), "missing `{want}` in {errs:#?}");
    }
}

#[test]
fn malformed_xml_is_a_located_error() {
    let errs =
        errors_of("<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"M\">\n    <Sequence>\n  </BehaviorTree>\n</root>");
    assert_eq!(errs.len(), 1, "{errs:?}");
    assert!(errs[0].starts_with("t.xml:"), "{errs:?}");
    for bad in [
        "",
        "<",
        "<root",
        "<root><BehaviorTree>",
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"x\"><A/></BehaviorTree></root>",
    ] {
        let _ = errors_of(bad);
    }
}

#[test]
fn v3_files_load_with_warnings() {
    let f = Factory::new();
    let xml = r#"<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SequenceStar><AlwaysSuccess/><RetryUntilSuccesful num_attempts="2"><AlwaysSuccess/></RetryUntilSuccesful></SequenceStar>
  </BehaviorTree>
</root>"#;
    let p = f.load_str(xml, "v3.xml").expect("v3 tree loads");
    let warns = p.warnings();
    assert!(warns.iter().any(|w| w.message.contains("v3")), "{warns:?}");
    assert!(warns.iter().any(|w| w.message.contains("SequenceStar")), "{warns:?}");
    assert!(warns.iter().all(|w| w.severity == Severity::Warning));
    let mut t = f.create_tree(&p, None).unwrap();
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success);
}

#[test]
fn blackboard_types_are_checked_across_subtrees() {
    let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Repeat num_cycles="{n}"><AlwaysSuccess/></Repeat>
      <SubTree ID="Sub" hz="{n}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <RateController hz="{hz}"><AlwaysSuccess/></RateController>
  </BehaviorTree>
</root>"#;
    let errs = errors_of(xml);
    assert_eq!(errs.len(), 1, "{errs:?}");
    assert!(
        errs[0].contains("t.xml:9:21: blackboard entry `hz` has type `int`"),
        "{errs:?}"
    );
    assert!(errs[0].contains("expects `double`"), "{errs:?}");
}

#[test]
fn exponential_subtree_expansion_is_refused() {
    // Each tree uses the next one twice: 2^40 nodes if expanded.
    let mut xml = String::from("<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">\n");
    for i in 0..40 {
        xml.push_str(&format!(
            "<BehaviorTree ID=\"T{i}\"><Sequence><SubTree ID=\"T{n}\"/><SubTree ID=\"T{n}\"/></Sequence></BehaviorTree>\n",
            n = i + 1
        ));
    }
    xml.push_str("<BehaviorTree ID=\"T40\"><AlwaysSuccess/></BehaviorTree>\n</root>");
    let errs = errors_of(&xml);
    assert_eq!(errs.len(), 1, "{errs:?}");
    assert!(errs[0].contains("more than 65534 nodes"), "{errs:?}");
}

#[test]
fn deep_subtree_chains_are_refused_not_overflowed() {
    let mut xml = String::from("<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">\n");
    for i in 0..300 {
        let open: String = "<Sequence>".repeat(10);
        let close: String = "</Sequence>".repeat(10);
        xml.push_str(&format!(
            "<BehaviorTree ID=\"T{i}\">{open}<SubTree ID=\"T{}\"/>{close}</BehaviorTree>\n",
            i + 1
        ));
    }
    xml.push_str("<BehaviorTree ID=\"T300\"><AlwaysSuccess/></BehaviorTree>\n</root>");
    let errs = errors_of(&xml);
    assert_eq!(errs.len(), 1, "{errs:?}");
    assert!(errs[0].contains("nested deeper than 256"), "{errs:?}");
}

#[test]
fn trees_are_send() {
    fn is_send<T: Send>() {}
    is_send::<bt_runtime::Tree>();
    is_send::<bt_runtime::Factory>();
}

#[test]
fn a_single_document_at_the_depth_limit_checks_without_overflow() {
    let depth = 250;
    let xml = format!(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">{}<AlwaysSuccess/>{}</BehaviorTree></root>",
        "<Sequence>".repeat(depth),
        "</Sequence>".repeat(depth)
    );
    let f = Factory::new();
    let mut t = f.create_tree_from_text(&xml, None).unwrap();
    assert_eq!(t.tick_once().unwrap(), NodeStatus::Success);
    let too_deep = format!(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">{}<AlwaysSuccess/>{}</BehaviorTree></root>",
        "<Sequence>".repeat(300),
        "</Sequence>".repeat(300)
    );
    let errs = errors_of(&too_deep);
    assert_eq!(errs.len(), 1, "{errs:?}");
    assert!(errs[0].contains("nested deeper than 256"), "{errs:?}");
}
