//! Tests of the loggers: exact `.btlog` bytes, the reader, the background writer, the tree XML
//! header against a real tree, and the text logger's lines.

use std::io::Write;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use super::btlog::{write_header, MAGIC, MAX_OFFSET_US, PROTOCOL, RECORD_LEN};
use super::*;
use crate::clock::ManualClock;
use crate::factory::Factory;
use crate::observer::TransitionRecorder;
use crate::status::NodeStatus;

/// A writer whose bytes stay readable after the logger took it.
#[derive(Clone, Default)]
struct SharedBuf(Arc<Mutex<Vec<u8>>>);

impl Write for SharedBuf {
    fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
        self.0.lock().unwrap().extend_from_slice(b);
        Ok(b.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

impl SharedBuf {
    fn bytes(&self) -> Vec<u8> {
        self.0.lock().unwrap().clone()
    }
}

#[test]
fn header_bytes_follow_the_file_logger2_layout() {
    let xml = "<root BTCPP_format=\"4\"/>";
    let mut out = Vec::new();
    write_header(&mut out, xml, 0x0102_0304_0506_0708).unwrap();
    assert_eq!(&out[..18], b"BTCPP4-FileLogger2");
    assert_eq!(out[18], 1, "protocol byte");
    assert_eq!(
        &out[19..23],
        &(xml.len() as i32).to_le_bytes(),
        "XML length, i32 little-endian"
    );
    assert_eq!(&out[23..23 + xml.len()], xml.as_bytes());
    assert_eq!(
        &out[23 + xml.len()..],
        &[8, 7, 6, 5, 4, 3, 2, 1],
        "first timestamp, i64 little-endian"
    );
    assert_eq!(out.len(), 18 + 1 + 4 + xml.len() + 8);
}

#[test]
fn record_bytes_are_6_byte_time_2_byte_uid_1_byte_status() {
    let r = TransitionRecord {
        offset_us: 0x0000_0102_0304_0506,
        uid: 0x0A0B,
        status: 3,
    };
    assert_eq!(r.encode(), [0x06, 0x05, 0x04, 0x03, 0x02, 0x01, 0x0B, 0x0A, 0x03]);
    assert_eq!(TransitionRecord::decode(&r.encode()), r);
    let late = TransitionRecord {
        offset_us: u64::MAX,
        uid: 1,
        status: 1,
    };
    assert_eq!(
        TransitionRecord::decode(&late.encode()).offset_us,
        MAX_OFFSET_US,
        "saturates, never wraps"
    );
}

#[test]
fn reader_rejects_damaged_files() {
    let mut out = Vec::new();
    write_header(&mut out, "<root/>", 5).unwrap();
    out.extend_from_slice(
        &TransitionRecord {
            offset_us: 7,
            uid: 2,
            status: 1,
        }
        .encode(),
    );
    let log = Btlog::parse(&out).unwrap();
    assert_eq!(
        (log.protocol, log.tree_xml.as_str(), log.first_timestamp_us),
        (PROTOCOL, "<root/>", 5)
    );
    assert_eq!(
        log.transitions,
        [TransitionRecord {
            offset_us: 7,
            uid: 2,
            status: 1
        }]
    );

    assert!(matches!(Btlog::parse(b"BTCPP3-FileLogger"), Err(BtlogError::BadMagic)));
    assert!(matches!(
        Btlog::parse(&out[..25]),
        Err(BtlogError::Truncated { what: "tree XML", .. })
    ));
    let header_only = out.len() - RECORD_LEN;
    assert!(matches!(
        Btlog::parse(&out[..header_only - 1]),
        Err(BtlogError::Truncated {
            what: "first timestamp",
            ..
        })
    ));
    let err = Btlog::parse(&out[..out.len() - 2]).unwrap_err();
    assert_eq!(
        err.to_string(),
        "truncated .btlog: 0 complete transitions, then 7 stray bytes"
    );
    let mut negative = out.clone();
    negative[19..23].copy_from_slice(&(-1i32).to_le_bytes());
    assert!(Btlog::parse(&negative).is_err());
    assert!(MAGIC.len() == 18);
}

#[test]
fn writer_stores_offsets_from_the_clock_base() {
    let buf = SharedBuf::default();
    let logger = FileLogger2::with_writer(
        Box::new(buf.clone()),
        "<root/>",
        Duration::from_secs(10),
        1_700_000_000_000_000,
    )
    .unwrap();
    logger.record(Duration::from_secs(10), 1, 1);
    logger.record(Duration::from_micros(10_000_250), 2, 2);
    logger.record(Duration::from_secs(9), 3, 3); // before the base: saturates to 0
    logger.flush().unwrap();
    logger.record(Duration::from_secs(12), 1, 0);
    logger.finish().unwrap();
    let log = Btlog::parse(&buf.bytes()).unwrap();
    assert_eq!(log.first_timestamp_us, 1_700_000_000_000_000);
    let got: Vec<_> = log.transitions.iter().map(|t| (t.offset_us, t.uid, t.status)).collect();
    assert_eq!(got, [(0, 1, 1), (250, 2, 2), (0, 3, 3), (2_000_000, 1, 0)]);
}

#[test]
fn create_requires_the_btlog_extension() {
    let path = std::env::temp_dir().join("bt_runtime_logger_test.txt");
    let err = FileLogger2::create(&path, "<root/>", Duration::ZERO).unwrap_err();
    assert!(err.to_string().contains("must end in '.btlog'"), "{err}");
    assert!(!path.exists());
}

#[test]
fn write_errors_are_reported_not_panicked() {
    struct Failing(usize);
    impl Write for Failing {
        fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
            if self.0 == 0 {
                return Err(std::io::Error::other("disk full"));
            }
            self.0 -= 1;
            Ok(b.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }
    assert!(FileLogger2::with_writer(Box::new(Failing(0)), "<root/>", Duration::ZERO, 0).is_err());
    let logger = FileLogger2::with_writer(Box::new(Failing(5)), "<root/>", Duration::ZERO, 0).unwrap();
    logger.record(Duration::ZERO, 1, 1);
    let err = logger.flush().unwrap_err();
    assert_eq!(err.to_string(), "I/O error writing the .btlog: disk full");
}

const TREE: &str = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="root_seq">
      <Script code="n := 0"/>
      <SubTree ID="Inner" value="{n}"/>
      <AlwaysSuccess name="done" _skipIf="n &gt; 5"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inner">
    <Fallback>
      <AlwaysFailure/>
      <Sleep msec="100"/>
    </Fallback>
  </BehaviorTree>
</root>"#;

fn tree_with_clock() -> (Factory, crate::tree::Tree, Arc<ManualClock>) {
    let clock = Arc::new(ManualClock::new());
    let mut factory = Factory::new();
    factory.set_clock(clock.clone());
    let tree = factory.create_tree_from_text(TREE, None).unwrap();
    (factory, tree, clock)
}

#[test]
fn tree_xml_has_every_node_once_with_its_uid() {
    let (factory, tree, _clock) = tree_with_clock();
    let xml = tree_xml(&tree, Some(&factory));
    // Every node's uid appears exactly once, on an element named after its registration ID.
    let mut reader = quick_xml::Reader::from_str(&xml);
    let mut seen = Vec::new();
    let mut trees = Vec::new();
    loop {
        match reader.read_event().unwrap() {
            quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e) => {
                let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
                let attr = |k: &str| {
                    e.attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == k.as_bytes())
                        .map(|a| a.unescape_value().unwrap().into_owned())
                };
                if name == "BehaviorTree" {
                    trees.push((attr("ID").unwrap(), attr("_fullpath").unwrap()));
                }
                if let Some(uid) = attr("_uid") {
                    seen.push((uid.parse::<u16>().unwrap(), name));
                }
            }
            quick_xml::events::Event::Eof => break,
            _ => {}
        }
    }
    let mut expected: Vec<_> = tree.nodes().map(|n| (n.uid, n.registration_id.to_owned())).collect();
    seen.sort();
    expected.sort();
    assert_eq!(seen, expected, "xml:\n{xml}");
    assert_eq!(trees.len(), 2);
    assert_eq!(trees[0], ("Main".to_owned(), String::new()));
    assert_eq!(trees[1].0, "Inner");
    let subtree = tree.nodes().find(|n| n.registration_id == "SubTree").unwrap();
    assert_eq!(
        trees[1].1, subtree.path,
        "the subtree's _fullpath is the SubTree node's path"
    );
    assert!(
        xml.contains("<TreeNodesModel>") && xml.contains("<Action ID=\"Sleep\">"),
        "{xml}"
    );
    assert!(xml.contains("value=\"{n}\""), "remappings are kept: {xml}");
    assert!(xml.contains("_skipIf=\"n &gt; 5\""), "scripts are escaped: {xml}");
}

#[test]
fn file_logger_replays_what_the_tree_did() {
    let (factory, mut tree, clock) = tree_with_clock();
    clock.advance_ms(1000);
    let path = std::env::temp_dir().join(format!("bt_runtime_logger_{}.btlog", std::process::id()));
    let logger = FileLogger2::for_tree(&path, &tree, Some(&factory)).unwrap();
    let id = tree.add_observer(Box::new(logger));
    let recorder = TransitionRecorder::new();
    tree.add_observer(Box::new(recorder.clone()));
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Running);
    clock.advance_ms(150);
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Success);
    drop(tree.remove_observer(id)); // joins the writer thread and flushes
    let log = Btlog::parse(&std::fs::read(&path).unwrap()).unwrap();
    let _ = std::fs::remove_file(&path);

    assert_eq!(log.tree_xml, tree_xml(&tree, Some(&factory)));
    let expected: Vec<_> = recorder
        .take()
        .iter()
        .map(|t| {
            let offset_us = (t.timestamp - Duration::from_secs(1)).as_micros() as u64;
            TransitionRecord {
                offset_us,
                uid: t.uid,
                status: t.new.code(),
            }
        })
        .collect();
    assert!(expected.len() > 6, "the tree made transitions: {expected:?}");
    assert!(
        expected.iter().any(|t| t.offset_us == 150_000),
        "second tick at +150 ms"
    );
    assert!(expected.iter().any(|t| t.status == 0), "transitions to IDLE are logged");
    assert_eq!(log.transitions, expected);
}

#[test]
fn text_logger_prints_btcpp_style_lines() {
    let (_factory, mut tree, clock) = tree_with_clock();
    clock.set(Duration::from_millis(2500));
    let mut logger = TextLogger::new(Vec::new(), &tree);
    let uid = tree.find("done").map(|n| n.uid).unwrap();
    use crate::observer::TreeObserver;
    logger.on_transition(
        clock_now(&tree),
        uid,
        "Main/done",
        NodeStatus::Idle,
        NodeStatus::Running,
    );
    logger.on_transition(
        clock_now(&tree),
        uid,
        "Main/done",
        NodeStatus::Running,
        NodeStatus::Idle,
    );
    logger.full_paths = true;
    logger.colored = true;
    logger.on_transition(
        clock_now(&tree),
        uid,
        "Main/done",
        NodeStatus::Running,
        NodeStatus::Success,
    );
    let text = String::from_utf8(logger.into_inner()).unwrap();
    assert_eq!(
        text,
        "[2.500]: done                      IDLE -> RUNNING\n\
         [2.500]: Main/done                 \x1b[33mRUNNING\x1b[0m -> \x1b[32mSUCCESS\x1b[0m\n"
    );
    // And as a real observer of a ticking tree.
    let lines = Arc::new(Mutex::new(Vec::new()));
    struct Lines(Arc<Mutex<Vec<u8>>>);
    impl Write for Lines {
        fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
            self.0.lock().unwrap().extend_from_slice(b);
            Ok(b.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }
    tree.add_observer(Box::new(TextLogger::new(Lines(lines.clone()), &tree)));
    tree.tick_once().unwrap();
    let text = String::from_utf8(lines.lock().unwrap().clone()).unwrap();
    assert!(text.contains("root_seq                  IDLE -> RUNNING"), "{text}");
    assert!(!text.contains("-> IDLE"), "IDLE transitions hidden by default: {text}");
}

fn clock_now(tree: &crate::tree::Tree) -> Duration {
    tree.clock().now()
}
