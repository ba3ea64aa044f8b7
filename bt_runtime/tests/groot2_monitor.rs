//! Groot2 live monitoring over real ZeroMQ on loopback: a REQ client sends the requests Groot2
//! sends, built here byte by byte from BT.CPP's `groot2_protocol.h` layout (not with the
//! publisher's own encoders), and checks the replies: FULLTREE XML with `_uid` on every node,
//! STATUS bytes before and after ticks, BLACKBOARD MessagePack, recording, re-attaching, error
//! replies to malformed or unsupported requests, and a bind conflict. Ports 47310-47339.
#![cfg(feature = "groot2")]
#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use std::io::Write;
use std::sync::Arc;
use std::time::Duration;

use bt_runtime::loggers::{Groot2Publisher, Groot2Settings};
use bt_runtime::{Factory, ManualClock, NodeStatus, Tree};
use zeromq::{ReqSocket, Socket, SocketRecv, SocketSend, ZmqMessage};

/// Guards every wait so a broken server fails the test instead of hanging it (not a timing check).
const GUARD: Duration = Duration::from_secs(10);

/// Main: Sequence(1) [Script(2), SubTree(3) -> Sub: Sequence(4) [Script(5), AlwaysSuccess(6)], Sleep(7)].
const XML: &str = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="seq">
      <Script code="a:=42; s:='hi'"/>
      <SubTree ID="Sub" name="sub"/>
      <Sleep msec="20"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Sequence>
      <Script code="local:=7"/>
      <AlwaysSuccess/>
    </Sequence>
  </BehaviorTree>
</root>"#;

const OTHER_XML: &str = r#"<root BTCPP_format="4"><BehaviorTree ID="Other">
  <Fallback><AlwaysFailure/><AlwaysSuccess/></Fallback>
</BehaviorTree></root>"#;

fn tree(xml: &str) -> (Factory, Tree, Arc<ManualClock>) {
    let clock = Arc::new(ManualClock::new());
    let mut factory = Factory::new();
    factory.set_clock(clock.clone());
    let tree = factory.create_tree_from_text(xml, None).unwrap();
    (factory, tree, clock)
}

fn settings(port: u16) -> Groot2Settings {
    Groot2Settings {
        blackboard_wait: Duration::from_millis(50),
        ..Groot2Settings::loopback(port)
    }
}

/// The 6-byte request header: protocol 2, type letter, unique id little-endian.
fn header(kind: u8, unique_id: u32) -> Vec<u8> {
    let mut h = vec![2, kind];
    h.extend_from_slice(&unique_id.to_le_bytes());
    h
}

struct Client {
    rt: tokio::runtime::Runtime,
    req: ReqSocket,
}

impl Client {
    fn connect(port: u16) -> Self {
        let rt = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .unwrap();
        let mut req = ReqSocket::new();
        rt.block_on(async {
            tokio::time::timeout(GUARD, req.connect(&format!("tcp://127.0.0.1:{port}")))
                .await
                .expect("connect timed out")
                .unwrap()
        });
        Client { rt, req }
    }

    /// Sends `parts`, calling `between` every 5 ms until the reply arrives.
    fn request_while(&mut self, parts: &[&[u8]], mut between: impl FnMut()) -> Vec<Vec<u8>> {
        let mut msg = ZmqMessage::from(parts[0].to_vec());
        for p in &parts[1..] {
            msg.push_back(p.to_vec().into());
        }
        let req = &mut self.req;
        self.rt.block_on(async move {
            req.send(msg).await.unwrap();
            let deadline = tokio::time::Instant::now() + GUARD;
            let mut reply = std::pin::pin!(req.recv());
            loop {
                tokio::select! {
                    r = &mut reply => return r.unwrap().into_vec().into_iter().map(|b| b.to_vec()).collect(),
                    _ = tokio::time::sleep(Duration::from_millis(5)) => between(),
                }
                assert!(tokio::time::Instant::now() < deadline, "no reply");
            }
        })
    }

    fn request(&mut self, parts: &[&[u8]]) -> Vec<Vec<u8>> {
        self.request_while(parts, || {})
    }
}

/// Checks the 22-byte reply header against the request and returns the tree id.
fn check_reply_header(reply: &[Vec<u8>], kind: u8, unique_id: u32) -> [u8; 16] {
    assert_ne!(
        reply[0],
        b"error",
        "error reply: {:?}",
        String::from_utf8_lossy(&reply[1])
    );
    assert_eq!(reply[0].len(), 22);
    assert_eq!(reply[0][..6], header(kind, unique_id)[..]);
    reply[0][6..].try_into().unwrap()
}

/// `(uid, status)` triples of a STATUS payload.
fn statuses(payload: &[u8]) -> Vec<(u16, u8)> {
    assert_eq!(payload.len() % 3, 0);
    payload
        .chunks(3)
        .map(|c| (u16::from_le_bytes([c[0], c[1]]), c[2]))
        .collect()
}

/// Every element inside a `<BehaviorTree>` of the XML, with its `_uid` (if any) and `_fullpath`.
fn tree_elements(xml: &str) -> Vec<(String, Option<u16>, Option<String>)> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut depth_in_tree = 0usize;
    let mut out = Vec::new();
    loop {
        let ev = reader.read_event().expect("FULLTREE XML parses");
        let (e, empty) = match &ev {
            quick_xml::events::Event::Start(e) => (e.clone(), false),
            quick_xml::events::Event::Empty(e) => (e.clone(), true),
            quick_xml::events::Event::End(e) => {
                if e.name().as_ref() == b"BehaviorTree" || depth_in_tree > 1 {
                    depth_in_tree = depth_in_tree.saturating_sub(1);
                }
                continue;
            }
            quick_xml::events::Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
        let attr = |key: &str| {
            e.attributes()
                .flatten()
                .find(|a| a.key.as_ref() == key.as_bytes())
                .map(|a| String::from_utf8(a.value.to_vec()).unwrap())
        };
        if name == "BehaviorTree" {
            if !empty {
                depth_in_tree = 1;
            }
            continue;
        }
        if depth_in_tree >= 1 {
            out.push((name, attr("_uid").map(|u| u.parse().unwrap()), attr("_fullpath")));
            if !empty {
                depth_in_tree += 1;
            }
        }
    }
    out
}

#[test]
fn fulltree_has_a_uid_on_every_node_and_status_follows_the_ticks() {
    let (factory, mut tree, clock) = tree(XML);
    let groot = Groot2Publisher::bind(settings(47310)).unwrap();
    groot.attach_to(&mut tree, Some(&factory));
    let mut client = Client::connect(47310);

    let reply = client.request(&[&header(b'T', 0xDEAD_BEEF)]);
    assert_eq!(reply.len(), 2);
    let tree_id = check_reply_header(&reply, b'T', 0xDEAD_BEEF);
    assert_eq!(tree_id[6] & 0xF0, 0x40, "UUID v4 version bits");
    let xml = String::from_utf8(reply[1].clone()).unwrap();
    assert!(xml.starts_with("<root BTCPP_format=\"4\">"), "{xml}");
    let elements = tree_elements(&xml);
    assert_eq!(elements.len(), 7, "{elements:?}");
    let mut uids: Vec<u16> = elements
        .iter()
        .map(|(n, u, _)| u.unwrap_or_else(|| panic!("<{n}> has no _uid")))
        .collect();
    uids.sort();
    assert_eq!(uids, (1..=7).collect::<Vec<u16>>());
    assert_eq!(usize::from(*uids.last().unwrap()), tree.node_count());

    // Before any tick every node is IDLE; BT.CPP lists the main tree's nodes, then the SubTree's.
    let reply = client.request(&[&header(b'S', 1)]);
    assert_eq!(check_reply_header(&reply, b'S', 1), tree_id);
    let order: Vec<u16> = statuses(&reply[1]).iter().map(|s| s.0).collect();
    assert_eq!(order, [1, 2, 3, 7, 4, 5, 6]);
    assert!(statuses(&reply[1]).iter().all(|s| s.1 == 0));

    // Tick 1: Sleep RUNNING, so the Sequence is RUNNING; the SubTree ran to SUCCESS and its
    // nodes were reset to IDLE (10 + SUCCESS).
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Running);
    let reply = client.request(&[&header(b'S', 2)]);
    let got: Vec<(u16, u8)> = statuses(&reply[1]);
    assert_eq!(got, [(1, 1), (2, 2), (3, 2), (7, 1), (4, 12), (5, 12), (6, 12)]);

    // Tick 2 after the Sleep: everything completed and was reset: IDLE from SUCCESS.
    clock.advance_ms(30);
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Success);
    let reply = client.request(&[&header(b'S', 3)]);
    assert!(
        statuses(&reply[1]).iter().all(|&(_, s)| s == 12),
        "{:?}",
        statuses(&reply[1])
    );
}

#[test]
fn malformed_and_unsupported_requests_get_error_replies() {
    let (factory, mut tree, _) = tree(XML);
    let groot = Groot2Publisher::bind(settings(47312)).unwrap();
    let mut client = Client::connect(47312);

    // Before a tree is attached: an error, not a hang.
    let reply = client.request(&[&header(b'T', 1)]);
    assert_eq!(reply[0], b"error");
    groot.attach_to(&mut tree, Some(&factory));

    let error = |reply: Vec<Vec<u8>>| {
        assert_eq!(reply.len(), 2, "{reply:?}");
        assert_eq!(reply[0], b"error");
        String::from_utf8(reply[1].clone()).unwrap()
    };
    assert_eq!(error(client.request(&[&[2, b'T', 1]])), "wrong request header");
    assert_eq!(error(client.request(&[&[]])), "wrong request header");
    assert_eq!(
        error(client.request(&[&[2, b'T', 1, 2, 3, 4, 5]])),
        "wrong request header"
    );
    assert_eq!(error(client.request(&[&header(b'?', 7)])), "Request not recognized");
    assert_eq!(error(client.request(&[&header(b'N', 7)])), "Request not recognized");
    assert_eq!(error(client.request(&[&header(b'B', 8)])), "must be 2 parts message");
    assert_eq!(error(client.request(&[&header(b'r', 8)])), "must be 2 parts message");
    let hook = br#"{"enabled":true,"uid":2,"mode":0,"once":false,"desired_status":"SUCCESS","position":0}"#;
    for kind in [b'I', b'R', b'U'] {
        let e = error(client.request(&[&header(kind, 9), hook]));
        assert!(e.contains("not supported"), "{e}");
    }
    // What Groot2 sends on connect and disconnect still succeeds (there are no hooks).
    for kind in [b'A', b'X'] {
        let reply = client.request(&[&header(kind, 10)]);
        check_reply_header(&reply, kind, 10);
        assert_eq!(reply.len(), 1);
    }
    let reply = client.request(&[&header(b'D', 11)]);
    check_reply_header(&reply, b'D', 11);
    assert_eq!(reply[1], b"[]");

    // Garbage on a raw TCP connection (not ZMTP) is dropped; the server keeps answering.
    let mut raw = std::net::TcpStream::connect(("127.0.0.1", 47312)).unwrap();
    let _ = raw.write_all(&[
        0xff, 0, 0, 0, 0, 0, 0, 0, 1, 0x7f, 3, 0, b'N', b'U', b'L', b'L', 0xde, 0xad,
    ]);
    drop(raw);
    let reply = client.request(&[&header(b'T', 12)]);
    check_reply_header(&reply, b'T', 12);
}

#[test]
fn blackboard_dump_is_messagepack_of_the_requested_blackboards() {
    let (factory, mut tree, _) = tree(XML);
    let groot = Groot2Publisher::bind(settings(47314)).unwrap();
    groot.attach_to(&mut tree, Some(&factory));
    let mut client = Client::connect(47314);

    let reply = client.request(&[&header(b'T', 1)]);
    let xml = String::from_utf8(reply[1].clone()).unwrap();
    let sub_path = tree_elements(&xml)
        .into_iter()
        .find(|(n, _, _)| n == "SubTree")
        .and_then(|(_, _, p)| p)
        .expect("SubTree _fullpath");

    // Answered at the end of the next tick: {"Main": {"a": 42, "s": "hi"}}.
    let reply = client.request_while(&[&header(b'B', 2), b"Main"], || {
        let _ = tree.tick_once();
    });
    check_reply_header(&reply, b'B', 2);
    let mut want = vec![0x81, 0xa4];
    want.extend_from_slice(b"Main");
    let main_bb = [0x82, 0xa1, b'a', 42, 0xa1, b's', 0xa2, b'h', b'i'];
    want.extend_from_slice(&main_bb);
    assert_eq!(reply[1], want);

    // Nothing known: nil (an empty JSON value), as BT.CPP.
    let reply = client.request_while(&[&header(b'B', 3), b"nonexistent"], || {
        let _ = tree.tick_once();
    });
    assert_eq!(reply[1], [0xc0]);

    // A SubTree's blackboard brings the main tree's along as ROOT (BT.CPP 4.10); unknown names
    // are skipped. Keys sorted: "ROOT" < the subtree's path.
    let request = format!("nonexistent;{sub_path}");
    let reply = client.request_while(&[&header(b'B', 4), request.as_bytes()], || {
        let _ = tree.tick_once();
    });
    let mut want = vec![0x82, 0xa4];
    want.extend_from_slice(b"ROOT");
    want.extend_from_slice(&main_bb);
    want.push(0xa0 | u8::try_from(sub_path.len()).unwrap());
    want.extend_from_slice(sub_path.as_bytes());
    want.extend_from_slice(&[0x81, 0xa5]);
    want.extend_from_slice(b"local");
    want.push(7);
    assert_eq!(reply[1], want);

    // With no tick, the last dump (of the same names) is served; other names get an error reply.
    let reply = client.request(&[&header(b'B', 5), request.as_bytes()]);
    check_reply_header(&reply, b'B', 5);
    assert_eq!(reply[1], want);
    let reply = client.request(&[&header(b'B', 6), b"Main"]);
    assert_eq!(reply[0], b"error");
    assert!(String::from_utf8_lossy(&reply[1]).contains("not ticked"));
}

#[test]
fn recording_returns_the_transitions_since_start() {
    let (factory, mut tree, clock) = tree(XML);
    let groot = Groot2Publisher::bind(settings(47316)).unwrap();
    groot.attach_to(&mut tree, Some(&factory));
    let mut client = Client::connect(47316);

    let reply = client.request(&[&header(b'r', 1), b"start"]);
    check_reply_header(&reply, b'r', 1);
    let start_us: i64 = String::from_utf8(reply[1].clone()).unwrap().parse().unwrap();
    assert!(
        start_us > 1_600_000_000_000_000,
        "wall-clock µs since the epoch: {start_us}"
    );

    clock.advance_ms(5);
    assert_eq!(tree.tick_once().unwrap(), NodeStatus::Running);
    let reply = client.request(&[&header(b't', 2)]);
    check_reply_header(&reply, b't', 2);
    let records: Vec<(u64, u16, u8)> = reply[1]
        .chunks(9)
        .map(|c| {
            let mut ts = [0u8; 8];
            ts[..6].copy_from_slice(&c[..6]);
            (u64::from_le_bytes(ts), u16::from_le_bytes([c[6], c[7]]), c[8])
        })
        .collect();
    assert_eq!(reply[1].len() % 9, 0);
    // The Sequence went RUNNING first, 5 ms after start; the Sleep is the last to go RUNNING.
    assert_eq!(records.first(), Some(&(5000, 1, 1)));
    assert_eq!(records.last(), Some(&(5000, 7, 1)));
    assert!(records.contains(&(5000, 2, 2)), "Script SUCCESS: {records:?}");
    // Transitions to IDLE carry the plain IDLE code (0) here, not 10 + previous.
    assert!(records.contains(&(5000, 4, 0)), "{records:?}");

    // Taken once; stop ends the recording.
    let reply = client.request(&[&header(b't', 3)]);
    assert!(reply[1].is_empty());
    let reply = client.request(&[&header(b'r', 4), b"stop"]);
    assert_eq!(reply.len(), 1);
    clock.advance_ms(30);
    tree.tick_once().unwrap();
    let reply = client.request(&[&header(b't', 5)]);
    assert!(reply[1].is_empty());
}

#[test]
fn attaching_another_tree_changes_the_tree_id_and_xml() {
    let (factory, mut tree, _) = tree(XML);
    let groot = Groot2Publisher::bind(settings(47318)).unwrap();
    let first = groot.attach_to(&mut tree, Some(&factory));
    let mut client = Client::connect(47318);
    let a = client.request(&[&header(b'T', 1)]);
    let id_a = check_reply_header(&a, b'T', 1);

    drop(tree.remove_observer(first));
    let (factory2, mut other, _) = tree_other();
    groot.attach_to(&mut other, Some(&factory2));
    let b = client.request(&[&header(b'T', 2)]);
    let id_b = check_reply_header(&b, b'T', 2);
    assert_ne!(id_a, id_b);
    let xml = String::from_utf8(b[1].clone()).unwrap();
    assert!(xml.contains("<BehaviorTree ID=\"Other\""), "{xml}");
    assert_eq!(tree_elements(&xml).len(), 3);
    other.tick_once().unwrap();
    let s = client.request(&[&header(b'S', 3)]);
    // Fallback SUCCESS then reset; AlwaysFailure and AlwaysSuccess reset too: 10 + status.
    assert_eq!(statuses(&s[1]), [(1, 12), (2, 13), (3, 12)]);

    groot.detach();
    let reply = client.request(&[&header(b'S', 4)]);
    assert_eq!(reply[0], b"error");
}

fn tree_other() -> (Factory, Tree, Arc<ManualClock>) {
    tree(OTHER_XML)
}

#[test]
fn a_taken_port_is_a_bind_error_naming_it_and_drop_frees_the_ports() {
    let first = Groot2Publisher::bind(settings(47330)).unwrap();
    let e = Groot2Publisher::bind(settings(47330)).unwrap_err().to_string();
    assert!(e.contains("REP") && e.contains("47330"), "{e}");
    // The PUB port (server_port + 1) is checked too.
    let e = Groot2Publisher::bind(settings(47329)).unwrap_err().to_string();
    assert!(e.contains("PUB") && e.contains("47330"), "{e}");
    drop(first);
    let again = Groot2Publisher::bind(settings(47330));
    assert!(again.is_ok(), "{:?}", again.err());
    let e = Groot2Publisher::bind(Groot2Settings::loopback(65535))
        .unwrap_err()
        .to_string();
    assert!(e.contains("server_port"), "{e}");
}
