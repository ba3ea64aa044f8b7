//! With the Groot2 publisher attached (a client connected, recording on), the tick thread still
//! allocates nothing in steady state: the observer only writes status bytes into the buffer it
//! made at attach time and into a pre-allocated recording ring. Port 47340 (and 47341).
#![cfg(feature = "groot2")]
#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

#[path = "../benches/mixed_tree.rs"]
mod mixed_tree;

#[path = "common/counting_alloc.rs"]
mod counting_alloc;

use std::time::Duration;

use bt_runtime::loggers::{Groot2Publisher, Groot2Settings};
use counting_alloc::{allocations_during, CountingAlloc};
use zeromq::{ReqSocket, Socket, SocketRecv, SocketSend, ZmqMessage};

#[global_allocator]
static GLOBAL: CountingAlloc = CountingAlloc;

/// Sends one request (6-byte header: protocol 2, type, id LE, plus optional parts) and returns
/// the reply's parts.
fn request(rt: &tokio::runtime::Runtime, req: &mut ReqSocket, kind: u8, extra: &[&[u8]]) -> Vec<Vec<u8>> {
    let mut header = vec![2, kind];
    header.extend_from_slice(&7u32.to_le_bytes());
    let mut msg = ZmqMessage::from(header);
    for p in extra {
        msg.push_back(p.to_vec().into());
    }
    rt.block_on(async {
        req.send(msg).await.unwrap();
        let reply = tokio::time::timeout(Duration::from_secs(10), req.recv())
            .await
            .expect("reply")
            .unwrap();
        reply.into_vec().into_iter().map(|b| b.to_vec()).collect()
    })
}

#[test]
fn ticks_with_the_publisher_attached_allocate_nothing() {
    let f = mixed_tree::factory();
    let (xml, nodes) = mixed_tree::mixed_tree_xml(1000);
    let mut tree = f.create_tree_from_text(&xml, None).unwrap();
    let groot = Groot2Publisher::bind(Groot2Settings::loopback(47340)).unwrap();
    groot.attach_to(&mut tree, Some(&f));

    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let mut req = ReqSocket::new();
    rt.block_on(req.connect("tcp://127.0.0.1:47340")).unwrap();
    let start = request(&rt, &mut req, b'r', &[b"start"]);
    assert_eq!(start[0].len(), 22, "recording started: {start:?}");

    for _ in 0..50 {
        let _ = tree.tick_once();
    }
    let n = allocations_during(|| {
        for _ in 0..200 {
            let _ = tree.tick_once();
        }
    });
    assert_eq!(n, 0, "allocations during 200 ticks with the Groot2 publisher attached");

    // The observer did record: the ring is full (1000 transitions of 9 bytes), and the status
    // buffer covers every node.
    let transitions = request(&rt, &mut req, b't', &[]);
    assert_eq!(transitions[1].len(), 9 * 1000);
    let status = request(&rt, &mut req, b'S', &[]);
    assert_eq!(status[1].len(), 3 * tree.node_count());
    assert!(tree.node_count() >= nodes);
    // The counter does count this thread's allocations.
    assert!(allocations_during(|| drop(vec![0u8; 64])) > 0);
}
