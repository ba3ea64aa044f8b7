//! Groot2 live monitoring, as BehaviorTree.CPP 4's `Groot2Publisher`: a ZeroMQ REP server on
//! `server_port` (1667 by default) answering Groot2's requests and a PUB socket on
//! `server_port + 1`, so Groot2 ("Monitor" mode, "Connect") shows a running tree's node statuses
//! live.
//!
//! # Protocol (BT.CPP's `groot2_protocol.h`, protocol id 2)
//!
//! Every request is a multipart ZeroMQ message whose first part is the 6-byte request header:
//! `protocol: u8 (2)`, `type: u8` (an ASCII letter, see [`RequestType`]), `unique_id: u32`
//! little-endian. A reply echoes it in a 22-byte header (protocol 2, the request's type and
//! unique id, then the 16-byte random id of the served tree, which changes when another tree is
//! attached) followed by the payload:
//!
//! | request | payload |
//! | --- | --- |
//! | `T` FULLTREE | the tree XML (`loggers::tree_xml`: BT.CPP's `WriteTreeToXML` with metadata, `_uid` on every node) |
//! | `S` STATUS | 3 bytes per node: uid `u16` LE, status (IDLE 0, RUNNING 1, SUCCESS 2, FAILURE 3, SKIPPED 4; IDLE reached from X is `10 + X`), nodes grouped by tree instance as BT.CPP |
//! | `B` BLACKBOARD | part 2 is `name;name;...` (the main tree's ID, or a SubTree's `_fullpath`); the reply is MessagePack of the JSON object `{name: {key: value}}` (plus `ROOT`, the main tree's blackboard, when a SubTree is asked), as BT.CPP 4.10 |
//! | `r` TOGGLE_RECORDING | part 2 `start` (reply payload: wall-clock µs since the epoch, decimal) or `stop` |
//! | `t` GET_TRANSITIONS | 9 bytes per transition recorded since the last call (at most 1000): µs since `start` as 6 bytes LE, uid `u16` LE, status `u8` |
//! | `A` REMOVE_ALL_HOOKS, `X` DISABLE_ALL_HOOKS | none (there are no hooks) |
//! | `D` HOOKS_DUMP | `[]` |
//!
//! An error reply is the two parts `error`, message: for a header that is not 6 bytes, an unknown
//! type, a request missing its second part, and `I`/`R`/`U` (hooks and breakpoints, which this
//! publisher does not support: a tick never waits for Groot2).
//!
//! # Threads and the tick
//!
//! The sockets live on the publisher's own thread (a current-thread tokio runtime running the
//! pure-Rust `zeromq` crate). The tick side ([`Groot2Observer`], the tree's observer) only writes
//! one status byte under a mutex per transition (as BT.CPP) and allocates nothing; a blackboard
//! request is answered by the observer at the end of the next tick
//! ([`crate::TreeObserver::after_tick`]); when no tick comes within
//! [`Groot2Settings::blackboard_wait`] the last dump of the same blackboards is served, or an
//! error reply says the tree is idle.
//!
//! ```no_run
//! # fn demo(factory: &bt_runtime::Factory, mut tree: bt_runtime::Tree) -> Result<(), bt_runtime::loggers::Groot2Error> {
//! use bt_runtime::loggers::{Groot2Publisher, Groot2Settings};
//! let groot = Groot2Publisher::bind(Groot2Settings::default())?; // 127.0.0.1:1667 and :1668
//! groot.attach_to(&mut tree, Some(factory));
//! loop {
//!     let _ = tree.tick_once();
//! }
//! # }
//! ```

use std::collections::{BTreeMap, VecDeque};
use std::net::{IpAddr, Ipv4Addr};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::Duration;

use thiserror::Error;
use tokio::sync::oneshot;
use zeromq::{PubSocket, RepSocket, Socket, SocketRecv, SocketSend, ZmqError, ZmqMessage};

use crate::blackboard::{BlackboardStore, ScopeId};
use crate::clock::Clock;
use crate::factory::Factory;
use crate::observer::TreeObserver;
use crate::status::{NodeKind, NodeStatus};
use crate::tree::{ObserverId, Tree};
use crate::value::Value;

/// BT.CPP's `Groot2Publisher` default port (REP; PUB is the next one).
pub const DEFAULT_SERVER_PORT: u16 = 1667;
/// `kProtocolID` of BT.CPP's `groot2_protocol.h`.
pub const PROTOCOL_ID: u8 = 2;
/// Bytes of a request header: protocol, type, unique id.
pub const REQUEST_HEADER_LEN: usize = 6;
/// Bytes of a reply header: the request header and the 16-byte tree id.
pub const REPLY_HEADER_LEN: usize = REQUEST_HEADER_LEN + 16;
/// Most transitions kept while recording (BT.CPP drops the oldest beyond 1000).
pub const MAX_RECORDED_TRANSITIONS: usize = 1000;
/// Bytes per transition in a GET_TRANSITIONS reply.
pub const TRANSITION_LEN: usize = 9;
/// How long a reply may wait to be queued (BT.CPP's send timeout, 1000 ms).
const SEND_TIMEOUT: Duration = Duration::from_millis(1000);
/// Message of the error reply to hook and breakpoint requests.
pub const HOOKS_NOT_SUPPORTED: &str = "breakpoints and hooks are not supported by this publisher (omninav's \
     Groot2Publisher only monitors: a tick never waits for Groot2)";

/// The request types of BT.CPP's `Monitor::RequestType` (the byte is the ASCII letter).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RequestType {
    /// `T`: the tree XML.
    FullTree,
    /// `S`: the status buffer.
    Status,
    /// `B`: blackboard values (MessagePack).
    Blackboard,
    /// `I`: insert a hook (not supported).
    HookInsert,
    /// `R`: remove a hook (not supported).
    HookRemove,
    /// `N`: breakpoint reached (sent by the executor on the PUB socket, never requested).
    BreakpointReached,
    /// `U`: unlock a breakpoint (not supported).
    BreakpointUnlock,
    /// `D`: the hooks as JSON.
    HooksDump,
    /// `A`: remove all hooks.
    RemoveAllHooks,
    /// `X`: disable all hooks.
    DisableAllHooks,
    /// `r`: start/stop recording transitions.
    ToggleRecording,
    /// `t`: the transitions recorded since the last call.
    GetTransitions,
}

impl RequestType {
    /// Every type, for iteration.
    pub const ALL: [RequestType; 12] = [
        RequestType::FullTree,
        RequestType::Status,
        RequestType::Blackboard,
        RequestType::HookInsert,
        RequestType::HookRemove,
        RequestType::BreakpointReached,
        RequestType::BreakpointUnlock,
        RequestType::HooksDump,
        RequestType::RemoveAllHooks,
        RequestType::DisableAllHooks,
        RequestType::ToggleRecording,
        RequestType::GetTransitions,
    ];

    /// The byte on the wire.
    pub fn code(self) -> u8 {
        match self {
            RequestType::FullTree => b'T',
            RequestType::Status => b'S',
            RequestType::Blackboard => b'B',
            RequestType::HookInsert => b'I',
            RequestType::HookRemove => b'R',
            RequestType::BreakpointReached => b'N',
            RequestType::BreakpointUnlock => b'U',
            RequestType::HooksDump => b'D',
            RequestType::RemoveAllHooks => b'A',
            RequestType::DisableAllHooks => b'X',
            RequestType::ToggleRecording => b'r',
            RequestType::GetTransitions => b't',
        }
    }

    /// The type of a wire byte (`None`: not one of BT.CPP's).
    pub fn from_code(code: u8) -> Option<Self> {
        Self::ALL.into_iter().find(|t| t.code() == code)
    }
}

/// The first part of every request (BT.CPP's `Monitor::RequestHeader`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RequestHeader {
    /// Protocol id (2).
    pub protocol: u8,
    /// Request type byte (see [`RequestType`]); kept raw so unknown types can be answered.
    pub request_type: u8,
    /// Client-chosen id, echoed in the reply.
    pub unique_id: u32,
}

impl RequestHeader {
    /// The 6 wire bytes: protocol, type, unique id (LE).
    pub fn encode(&self) -> [u8; REQUEST_HEADER_LEN] {
        let id = self.unique_id.to_le_bytes();
        [self.protocol, self.request_type, id[0], id[1], id[2], id[3]]
    }

    /// Parses exactly [`REQUEST_HEADER_LEN`] bytes (`None` for any other length).
    pub fn decode(bytes: &[u8]) -> Option<Self> {
        let b: &[u8; REQUEST_HEADER_LEN] = bytes.try_into().ok()?;
        Some(RequestHeader {
            protocol: b[0],
            request_type: b[1],
            unique_id: u32::from_le_bytes([b[2], b[3], b[4], b[5]]),
        })
    }
}

/// The first part of every non-error reply (BT.CPP's `Monitor::ReplyHeader`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReplyHeader {
    /// The request's header, with protocol set to [`PROTOCOL_ID`].
    pub request: RequestHeader,
    /// Random id of the served tree (UUID v4 layout), new for every attached tree.
    pub tree_id: [u8; 16],
}

impl ReplyHeader {
    /// The 22 wire bytes.
    pub fn encode(&self) -> [u8; REPLY_HEADER_LEN] {
        let mut out = [0u8; REPLY_HEADER_LEN];
        out[..REQUEST_HEADER_LEN].copy_from_slice(&self.request.encode());
        out[REQUEST_HEADER_LEN..].copy_from_slice(&self.tree_id);
        out
    }

    /// Parses exactly [`REPLY_HEADER_LEN`] bytes.
    pub fn decode(bytes: &[u8]) -> Option<Self> {
        if bytes.len() != REPLY_HEADER_LEN {
            return None;
        }
        let request = RequestHeader::decode(&bytes[..REQUEST_HEADER_LEN])?;
        let mut tree_id = [0u8; 16];
        tree_id.copy_from_slice(&bytes[REQUEST_HEADER_LEN..]);
        Some(ReplyHeader { request, tree_id })
    }
}

/// Where and how the publisher serves. Flat, with [`Default`] and [`Groot2Settings::validate`].
#[derive(Debug, Clone, PartialEq)]
pub struct Groot2Settings {
    /// Port of the REP server, [1, 65534]; the PUB socket takes `server_port + 1` (BT.CPP's
    /// `server_port`; Groot2's default is 1667).
    pub server_port: u16,
    /// Interface to bind: loopback (the default) or `0.0.0.0` for every interface (BT.CPP binds
    /// `tcp://*`, which a Groot2 on another machine needs).
    pub bind_address: IpAddr,
    /// How long a BLACKBOARD request waits for the next tick to read the blackboards, (0, 10 s].
    pub blackboard_wait: Duration,
}

impl Default for Groot2Settings {
    fn default() -> Self {
        Groot2Settings {
            server_port: DEFAULT_SERVER_PORT,
            bind_address: IpAddr::V4(Ipv4Addr::LOCALHOST),
            blackboard_wait: Duration::from_millis(200),
        }
    }
}

impl Groot2Settings {
    /// Loopback on `server_port` (and `server_port + 1`), other fields default.
    pub fn loopback(server_port: u16) -> Self {
        Groot2Settings {
            server_port,
            ..Self::default()
        }
    }

    /// Checks every field; the error names the field and its allowed range.
    pub fn validate(&self) -> Result<(), Groot2Error> {
        if !(1..=65534).contains(&self.server_port) {
            return Err(Groot2Error::InvalidSetting {
                field: "server_port",
                value: self.server_port.to_string(),
                reason: "must be in [1, 65534] (the PUB socket takes server_port + 1)".into(),
            });
        }
        if self.blackboard_wait.is_zero() || self.blackboard_wait > Duration::from_secs(10) {
            return Err(Groot2Error::InvalidSetting {
                field: "blackboard_wait",
                value: format!("{:?}", self.blackboard_wait),
                reason: "must be in (0, 10 s]".into(),
            });
        }
        Ok(())
    }

    fn endpoint(&self, port: u16) -> String {
        match self.bind_address {
            IpAddr::V4(a) => format!("tcp://{a}:{port}"),
            IpAddr::V6(a) => format!("tcp://[{a}]:{port}"),
        }
    }
}

/// Why the publisher could not start.
#[derive(Debug, Error)]
pub enum Groot2Error {
    /// A setting out of range.
    #[error("Groot2 publisher: {field} = {value}: {reason}")]
    InvalidSetting {
        /// The [`Groot2Settings`] field.
        field: &'static str,
        /// Its value.
        value: String,
        /// The allowed range.
        reason: String,
    },
    /// A socket could not bind (port in use, address not on this machine...).
    #[error("Groot2 publisher: cannot bind the {socket} socket to {endpoint}: {message}")]
    Bind {
        /// `REP` (server_port) or `PUB` (server_port + 1).
        socket: &'static str,
        /// The ZeroMQ endpoint.
        endpoint: String,
        /// The transport's error.
        message: String,
    },
    /// The server thread or its runtime could not start.
    #[error("Groot2 publisher: server thread: {0}")]
    Thread(String),
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    // Every value behind these locks stays consistent if a holder panicked (bytes, flags).
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// One recorded transition.
#[derive(Debug, Clone, Copy)]
struct Recorded {
    offset_us: u64,
    uid: u16,
    status: u8,
}

/// What the tick writes: the status buffer and the recording (one lock, as BT.CPP's
/// `status_mutex`).
struct Live {
    /// uid `u16` LE + status byte per node, in BT.CPP's order.
    status: Vec<u8>,
    recording: bool,
    record_start: Duration,
    transitions: VecDeque<Recorded>,
}

/// A blackboard question waiting for the next tick.
struct BlackboardQuery {
    names: String,
    reply: oneshot::Sender<Result<Vec<u8>, String>>,
}

/// Everything served about one attached tree.
struct Served {
    tree_id: [u8; 16],
    xml: Vec<u8>,
    /// Index in `Live::status` of each uid's status byte (`usize::MAX`: no such uid).
    status_index: Vec<usize>,
    live: Mutex<Live>,
    clock: Arc<dyn Clock>,
    /// Blackboard names Groot2 may ask for: the main tree's ID, then each SubTree's path.
    blackboard_names: Vec<(String, ScopeId)>,
    query_pending: AtomicBool,
    query: Mutex<Option<BlackboardQuery>>,
    /// The last dump built, for the names it answered.
    last_dump: Mutex<Option<(String, Vec<u8>)>>,
}

impl Served {
    fn new(tree: &Tree, factory: Option<&Factory>) -> Self {
        // BT.CPP lists nodes tree instance by tree instance (the main tree, then each SubTree in
        // depth-first order), each instance's nodes depth-first. Nodes come depth-first here; a
        // node belongs to the instance of its nearest SubTree ancestor (0: the main tree).
        let nodes: Vec<_> = tree.nodes().collect();
        let max_uid = nodes.iter().map(|n| usize::from(n.uid)).max().unwrap_or(0);
        let mut instance_of = vec![0u16; max_uid + 1];
        let mut kind_of = vec![None; max_uid + 1];
        let mut order: Vec<(u16, u16, NodeStatus)> = Vec::with_capacity(nodes.len());
        for n in &nodes {
            let instance = match n.parent_uid {
                Some(p) if kind_of[usize::from(p)] == Some(NodeKind::SubTree) => p,
                Some(p) => instance_of[usize::from(p)],
                None => 0,
            };
            instance_of[usize::from(n.uid)] = instance;
            kind_of[usize::from(n.uid)] = Some(n.kind);
            order.push((instance, n.uid, n.status));
        }
        order.sort_by_key(|&(instance, uid, _)| (instance, uid));
        let mut status = Vec::with_capacity(3 * order.len());
        let mut status_index = vec![usize::MAX; max_uid + 1];
        for (_, uid, s) in order {
            status.extend_from_slice(&uid.to_le_bytes());
            status_index[usize::from(uid)] = status.len();
            status.push(s.code());
        }
        let store = tree.blackboard();
        let mut blackboard_names = vec![(tree.main_tree_id().to_string(), 0)];
        blackboard_names.extend((1..store.scopes.len()).map(|i| (store.scope(i).path.clone(), i)));
        Served {
            tree_id: random_tree_id(),
            xml: super::tree_xml(tree, factory).into_bytes(),
            status_index,
            live: Mutex::new(Live {
                status,
                recording: false,
                record_start: Duration::ZERO,
                transitions: VecDeque::with_capacity(MAX_RECORDED_TRANSITIONS),
            }),
            clock: Arc::clone(tree.clock()),
            blackboard_names,
            query_pending: AtomicBool::new(false),
            query: Mutex::new(None),
            last_dump: Mutex::new(None),
        }
    }
}

/// A random 16-byte id with UUID v4's version and variant bits (as BT.CPP's `CreateRandomUUID`),
/// from the standard library's randomly seeded hasher.
fn random_tree_id() -> [u8; 16] {
    use std::hash::{BuildHasher, Hasher};
    let now = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    let mut out = [0u8; 16];
    for (i, half) in out.chunks_mut(8).enumerate() {
        let mut h = std::collections::hash_map::RandomState::new().build_hasher();
        h.write_usize(i);
        h.write_u128(now);
        half.copy_from_slice(&h.finish().to_le_bytes());
    }
    out[6] = (out[6] & 0x0F) | 0x40;
    out[8] = (out[8] & 0x3F) | 0x80;
    out
}

/// The tree's observer made by [`Groot2Publisher::attach`]: updates the served status buffer and
/// recording, and answers pending blackboard requests after each tick.
pub struct Groot2Observer {
    served: Arc<Served>,
}

impl std::fmt::Debug for Groot2Observer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Groot2Observer")
            .field("nodes", &(lock(&self.served.live).status.len() / 3))
            .finish_non_exhaustive()
    }
}

impl TreeObserver for Groot2Observer {
    fn on_transition(&mut self, timestamp: Duration, uid: u16, _path: &str, prev: NodeStatus, new: NodeStatus) {
        // BT.CPP's status buffer tells Groot2 where an IDLE node came from: 10 + previous status.
        let code = if new == NodeStatus::Idle {
            10 + prev.code()
        } else {
            new.code()
        };
        let Some(&at) = self.served.status_index.get(usize::from(uid)) else {
            return;
        };
        let mut live = lock(&self.served.live);
        if let Some(b) = live.status.get_mut(at) {
            *b = code;
        }
        if live.recording {
            if live.transitions.len() >= MAX_RECORDED_TRANSITIONS {
                live.transitions.pop_front();
            }
            let offset_us = u64::try_from(timestamp.saturating_sub(live.record_start).as_micros()).unwrap_or(u64::MAX);
            live.transitions.push_back(Recorded {
                offset_us,
                uid,
                status: new.code(),
            });
        }
    }

    fn after_tick(&mut self, blackboard: &BlackboardStore) {
        let served = &*self.served;
        if !served.query_pending.load(Ordering::Relaxed) || !served.query_pending.swap(false, Ordering::AcqRel) {
            return;
        }
        let Some(q) = lock(&served.query).take() else {
            return;
        };
        let dump = blackboard_dump(&served.blackboard_names, blackboard, &q.names);
        if let Ok(d) = &dump {
            *lock(&served.last_dump) = Some((q.names.clone(), d.clone()));
        }
        // The server may have stopped waiting; the dump stays in `last_dump` then.
        let _ = q.reply.send(dump);
    }
}

/// BT.CPP's name of the main tree's blackboard when it is exported alongside a SubTree's.
const ROOT_BLACKBOARD: &str = "ROOT";

/// MessagePack of `{name: {key: value}}` for the `;`-separated `request` (BT.CPP 4.10's
/// `generateBlackboardsDump`): unknown names are skipped, a SubTree's blackboard brings the main
/// tree's along as `ROOT`, and nothing known is `nil` (an empty JSON value).
fn blackboard_dump(names: &[(String, ScopeId)], store: &BlackboardStore, request: &str) -> Result<Vec<u8>, String> {
    let mut object: BTreeMap<&str, ScopeId> = BTreeMap::new();
    let mut root_exported = false;
    for name in request.split(';') {
        let Some(&(_, scope)) = names.iter().find(|(n, _)| n == name) else {
            continue;
        };
        let needs_root = scope != 0;
        if name == ROOT_BLACKBOARD && (needs_root || root_exported) {
            return Err(
                "blackboard dump request uses the reserved name [ROOT] together with the root blackboard \
                        export"
                    .into(),
            );
        }
        object.insert(name, scope);
        if needs_root && !root_exported {
            if object.contains_key(ROOT_BLACKBOARD) {
                return Err(
                    "blackboard dump request would overwrite the blackboard [ROOT] with the root blackboard \
                            export"
                        .into(),
                );
            }
            object.insert(ROOT_BLACKBOARD, 0);
            root_exported = true;
        }
    }
    let mut out = Vec::new();
    if object.is_empty() {
        msgpack::nil(&mut out);
        return Ok(out);
    }
    msgpack::map_len(&mut out, object.len());
    for (name, scope) in object {
        msgpack::str(&mut out, name);
        write_scope(&mut out, store, scope);
    }
    Ok(out)
}

/// One blackboard as BT.CPP's `ExportBlackboardToJSON`: its own keys, sorted; `nil` when it has
/// none. Values of other types (poses, paths...) are sent as their text, where BT.CPP sends null
/// for a type without a JSON converter.
fn write_scope(out: &mut Vec<u8>, store: &BlackboardStore, scope: ScopeId) {
    let entries = &store.scope(scope).entries;
    if entries.is_empty() {
        msgpack::nil(out);
        return;
    }
    let mut keys: Vec<(&String, usize)> = entries.iter().map(|(k, id)| (k, *id)).collect();
    keys.sort();
    msgpack::map_len(out, keys.len());
    for (key, id) in keys {
        msgpack::str(out, key);
        match &store.entry(id).value {
            Value::Empty => msgpack::nil(out),
            Value::Bool(b) => msgpack::bool(out, *b),
            Value::Int(i) => msgpack::int(out, *i),
            Value::Double(d) => msgpack::float(out, *d),
            Value::Str(s) => msgpack::str(out, s),
            Value::Any(a) => msgpack::str(out, &a.to_text()),
        }
    }
}

/// The MessagePack subset nlohmann::json's `to_msgpack` writes for our values, byte for byte
/// (smallest integer form, a double that is exactly a float as float32, big-endian).
mod msgpack {
    pub fn nil(out: &mut Vec<u8>) {
        out.push(0xc0);
    }

    pub fn bool(out: &mut Vec<u8>, b: bool) {
        out.push(if b { 0xc3 } else { 0xc2 });
    }

    pub fn int(out: &mut Vec<u8>, i: i64) {
        if (-32..128).contains(&i) {
            out.push(i as u8); // positive or negative fixint
            return;
        }
        // The smallest unsigned (for i >= 0) or signed width that holds it; its bytes are the
        // last `n` of the 64-bit big-endian two's complement.
        let (code, n) = match i {
            128..=0xff => (0xcc, 1),
            0x100..=0xffff => (0xcd, 2),
            0x1_0000..=0xffff_ffff => (0xce, 4),
            0x1_0000_0000.. => (0xcf, 8),
            -0x80..=-33 => (0xd0, 1),
            -0x8000..=-0x81 => (0xd1, 2),
            -0x8000_0000..=-0x8001 => (0xd2, 4),
            _ => (0xd3, 8),
        };
        out.push(code);
        out.extend_from_slice(&i.to_be_bytes()[8 - n..]);
    }

    pub fn float(out: &mut Vec<u8>, d: f64) {
        let f = d as f32;
        if d >= f64::from(f32::MIN) && d <= f64::from(f32::MAX) && f64::from(f) == d {
            out.push(0xca);
            out.extend_from_slice(&f.to_be_bytes());
        } else {
            out.push(0xcb);
            out.extend_from_slice(&d.to_be_bytes());
        }
    }

    /// A length prefix: the fix form below `fix_max`, then 8 (when `b8` exists), 16, 32 bits.
    fn len(out: &mut Vec<u8>, n: usize, fix: u8, fix_max: usize, b8: Option<u8>, b16: u8, b32: u8) {
        if n <= fix_max {
            out.push(fix | n as u8);
        } else if let (Some(code), Ok(v)) = (b8, u8::try_from(n)) {
            out.push(code);
            out.push(v);
        } else if let Ok(v) = u16::try_from(n) {
            out.push(b16);
            out.extend_from_slice(&v.to_be_bytes());
        } else {
            out.push(b32);
            out.extend_from_slice(&u32::try_from(n).unwrap_or(u32::MAX).to_be_bytes());
        }
    }

    pub fn str(out: &mut Vec<u8>, s: &str) {
        len(out, s.len(), 0xa0, 31, Some(0xd9), 0xda, 0xdb);
        out.extend_from_slice(s.as_bytes());
    }

    pub fn map_len(out: &mut Vec<u8>, n: usize) {
        len(out, n, 0x80, 15, None, 0xde, 0xdf);
    }
}

/// What the server thread reads: the tree being served.
struct Shared {
    current: Mutex<Option<Arc<Served>>>,
    settings: Groot2Settings,
}

/// The Groot2 server: binds on [`Groot2Publisher::bind`], serves the tree last attached with
/// [`Groot2Publisher::attach`] / [`Groot2Publisher::attach_to`], and stops (freeing both ports)
/// when dropped. One publisher can serve the trees of a program one after the other (Groot2 sees a
/// new tree id and fetches the new tree).
pub struct Groot2Publisher {
    shared: Arc<Shared>,
    stop: Option<oneshot::Sender<()>>,
    thread: Option<JoinHandle<()>>,
}

impl std::fmt::Debug for Groot2Publisher {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Groot2Publisher")
            .field("settings", &self.shared.settings)
            .finish_non_exhaustive()
    }
}

impl Groot2Publisher {
    /// Validates `settings`, binds the REP socket on `server_port` and the PUB socket on
    /// `server_port + 1`, and returns once both are bound (or with the reason they could not be).
    /// No tree is served until [`Groot2Publisher::attach`]: requests get an error reply until then.
    pub fn bind(settings: Groot2Settings) -> Result<Self, Groot2Error> {
        settings.validate()?;
        let shared = Arc::new(Shared {
            current: Mutex::new(None),
            settings,
        });
        let (ready_tx, ready_rx) = std::sync::mpsc::channel();
        let (stop_tx, stop_rx) = oneshot::channel();
        let worker = Arc::clone(&shared);
        let thread = std::thread::Builder::new()
            .name("groot2-server".to_owned())
            .spawn(
                move || match tokio::runtime::Builder::new_current_thread().enable_all().build() {
                    Ok(rt) => rt.block_on(serve(worker, stop_rx, ready_tx)),
                    Err(e) => {
                        let _ = ready_tx.send(Err(Groot2Error::Thread(format!("tokio runtime: {e}"))));
                    }
                },
            )
            .map_err(|e| Groot2Error::Thread(e.to_string()))?;
        let started = ready_rx
            .recv()
            .unwrap_or_else(|_| Err(Groot2Error::Thread("the server thread ended before binding".into())));
        match started {
            Ok(()) => Ok(Groot2Publisher {
                shared,
                stop: Some(stop_tx),
                thread: Some(thread),
            }),
            Err(e) => {
                let _ = thread.join();
                Err(e)
            }
        }
    }

    /// The settings it was bound with.
    pub fn settings(&self) -> &Groot2Settings {
        &self.shared.settings
    }

    /// Serves `tree` from now on (with a new tree id) and returns the observer that keeps its
    /// statuses current: add it to the tree (`tree.add_observer(Box::new(..))`), or use
    /// [`Groot2Publisher::attach_to`]. `factory` supplies the `<TreeNodesModel>` of the XML.
    /// The statuses start from the tree's current ones.
    pub fn attach(&self, tree: &Tree, factory: Option<&Factory>) -> Groot2Observer {
        let served = Arc::new(Served::new(tree, factory));
        *lock(&self.shared.current) = Some(Arc::clone(&served));
        Groot2Observer { served }
    }

    /// [`Groot2Publisher::attach`] and add the observer to `tree`; remove it with
    /// `tree.remove_observer(id)` when the tree is no longer served.
    pub fn attach_to(&self, tree: &mut Tree, factory: Option<&Factory>) -> ObserverId {
        let observer = self.attach(tree, factory);
        tree.add_observer(Box::new(observer))
    }

    /// Serves no tree (requests get an error reply) until the next attach.
    pub fn detach(&self) {
        *lock(&self.shared.current) = None;
    }
}

impl Drop for Groot2Publisher {
    fn drop(&mut self) {
        if let Some(stop) = self.stop.take() {
            let _ = stop.send(());
        }
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// The server thread: bind both sockets, then answer requests until stopped.
async fn serve(
    shared: Arc<Shared>,
    mut stop: oneshot::Receiver<()>,
    ready: std::sync::mpsc::Sender<Result<(), Groot2Error>>,
) {
    let settings = &shared.settings;
    let rep_endpoint = settings.endpoint(settings.server_port);
    let pub_endpoint = settings.endpoint(settings.server_port.saturating_add(1));
    let mut rep = RepSocket::new();
    if let Err(e) = rep.bind(&rep_endpoint).await {
        let _ = ready.send(Err(bind_error("REP", rep_endpoint, &e)));
        return;
    }
    // The PUB socket carries only BREAKPOINT_REACHED notifications in BT.CPP; with no
    // breakpoints it stays silent, but Groot2 connects to it, so it is bound.
    let mut publisher = PubSocket::new();
    if let Err(e) = publisher.bind(&pub_endpoint).await {
        let _ = ready.send(Err(bind_error("PUB", pub_endpoint, &e)));
        let _ = rep.close().await;
        return;
    }
    let _ = ready.send(Ok(()));
    loop {
        let received = tokio::select! {
            _ = &mut stop => break,
            r = rep.recv() => r,
        };
        match received {
            Ok(request) => {
                let reply = answer(&shared, &request).await;
                // A client that left, or stopped reading, loses its reply; the server goes on.
                let _ = tokio::time::timeout(SEND_TIMEOUT, rep.send(reply)).await;
            }
            Err(ZmqError::NoMessage) => {
                // No peer to read from: wait a little instead of spinning.
                tokio::select! {
                    _ = &mut stop => break,
                    _ = tokio::time::sleep(Duration::from_millis(10)) => {}
                }
            }
            // A peer's broken connection or malformed frames: that peer is dropped, others go on.
            Err(_) => {}
        }
    }
    let _ = rep.close().await;
    let _ = publisher.close().await;
}

fn bind_error(socket: &'static str, endpoint: String, e: &ZmqError) -> Groot2Error {
    Groot2Error::Bind {
        socket,
        endpoint,
        message: e.to_string(),
    }
}

/// BT.CPP's error reply: the parts `error` and the message.
fn error_reply(message: &str) -> ZmqMessage {
    let mut m = ZmqMessage::from("error");
    m.push_back(message.as_bytes().to_vec().into());
    m
}

/// The reply to one request.
async fn answer(shared: &Shared, request: &ZmqMessage) -> ZmqMessage {
    let Some(header) = request.get(0).and_then(|b| RequestHeader::decode(b)) else {
        return error_reply("wrong request header");
    };
    let Some(served) = lock(&shared.current).clone() else {
        return error_reply("no behavior tree is attached to the Groot2 publisher yet");
    };
    let reply_header = ReplyHeader {
        request: RequestHeader {
            protocol: PROTOCOL_ID,
            ..header
        },
        tree_id: served.tree_id,
    };
    let mut reply = ZmqMessage::from(reply_header.encode().to_vec());
    let second = request.get(1).map(|b| String::from_utf8_lossy(b).into_owned());
    let two_parts = request.len() == 2;
    let payload: Vec<u8> = match RequestType::from_code(header.request_type) {
        Some(RequestType::FullTree) => served.xml.clone(),
        Some(RequestType::Status) => lock(&served.live).status.clone(),
        Some(RequestType::Blackboard) => {
            let (true, Some(names)) = (two_parts, second) else {
                return error_reply("must be 2 parts message");
            };
            match blackboard(&served, shared.settings.blackboard_wait, names).await {
                Ok(dump) => dump,
                Err(e) => return error_reply(&e),
            }
        }
        Some(RequestType::HookInsert | RequestType::HookRemove | RequestType::BreakpointUnlock) => {
            return error_reply(HOOKS_NOT_SUPPORTED);
        }
        Some(RequestType::RemoveAllHooks | RequestType::DisableAllHooks) => return reply,
        Some(RequestType::HooksDump) => b"[]".to_vec(),
        Some(RequestType::ToggleRecording) => {
            let (true, Some(command)) = (two_parts, second) else {
                return error_reply("must be 2 parts message");
            };
            let mut live = lock(&served.live);
            match command.as_str() {
                "start" => {
                    live.record_start = served.clock.now();
                    live.transitions.clear();
                    live.recording = true;
                    super::file_logger::wall_clock_us().to_string().into_bytes()
                }
                "stop" => {
                    live.recording = false;
                    return reply;
                }
                _ => return reply,
            }
        }
        Some(RequestType::GetTransitions) => {
            let transitions = std::mem::replace(
                &mut lock(&served.live).transitions,
                VecDeque::with_capacity(MAX_RECORDED_TRANSITIONS),
            );
            let mut out = Vec::with_capacity(TRANSITION_LEN * transitions.len());
            for t in transitions {
                out.extend_from_slice(&t.offset_us.to_le_bytes()[..6]);
                out.extend_from_slice(&t.uid.to_le_bytes());
                out.push(t.status);
            }
            out
        }
        Some(RequestType::BreakpointReached) | None => return error_reply("Request not recognized"),
    };
    reply.push_back(payload.into());
    reply
}

/// Asks the tick for a dump of `names`; after `wait` without a tick, the last dump of the same
/// names, else an error naming why.
async fn blackboard(served: &Served, wait: Duration, names: String) -> Result<Vec<u8>, String> {
    let (tx, rx) = oneshot::channel();
    *lock(&served.query) = Some(BlackboardQuery {
        names: names.clone(),
        reply: tx,
    });
    served.query_pending.store(true, Ordering::Release);
    match tokio::time::timeout(wait, rx).await {
        Ok(Ok(dump)) => dump,
        _ => match &*lock(&served.last_dump) {
            Some((n, dump)) if *n == names => Ok(dump.clone()),
            _ => Err(format!(
                "the tree was not ticked within {} ms, and blackboards are read between ticks (is the tree idle?)",
                wait.as_millis()
            )),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn packed(f: impl FnOnce(&mut Vec<u8>)) -> Vec<u8> {
        let mut v = Vec::new();
        f(&mut v);
        v
    }

    #[test]
    fn headers_have_bt_cpp_layout() {
        let h = RequestHeader {
            protocol: 2,
            request_type: b'S',
            unique_id: 0x0403_0201,
        };
        assert_eq!(h.encode(), [2, b'S', 1, 2, 3, 4]);
        assert_eq!(RequestHeader::decode(&h.encode()), Some(h));
        assert_eq!(RequestHeader::decode(&[2, b'S', 1, 2, 3]), None);
        let r = ReplyHeader {
            request: h,
            tree_id: [9; 16],
        };
        let bytes = r.encode();
        assert_eq!(bytes.len(), 22);
        assert_eq!(&bytes[..6], &h.encode());
        assert_eq!(ReplyHeader::decode(&bytes), Some(r));
        for t in RequestType::ALL {
            assert_eq!(RequestType::from_code(t.code()), Some(t));
        }
        assert_eq!(RequestType::from_code(b'?'), None);
    }

    #[test]
    fn tree_ids_are_v4_uuids_and_differ() {
        let (a, b) = (random_tree_id(), random_tree_id());
        assert_ne!(a, b);
        for id in [a, b] {
            assert_eq!(id[6] & 0xF0, 0x40);
            assert_eq!(id[8] & 0xC0, 0x80);
        }
    }

    #[test]
    fn msgpack_matches_nlohmann_forms() {
        assert_eq!(packed(|o| msgpack::int(o, 5)), [5]);
        assert_eq!(packed(|o| msgpack::int(o, 200)), [0xcc, 200]);
        assert_eq!(packed(|o| msgpack::int(o, 300)), [0xcd, 1, 44]);
        assert_eq!(packed(|o| msgpack::int(o, 70_000)), [0xce, 0, 1, 0x11, 0x70]);
        assert_eq!(packed(|o| msgpack::int(o, -1)), [0xff]);
        assert_eq!(packed(|o| msgpack::int(o, -32)), [0xe0]);
        assert_eq!(packed(|o| msgpack::int(o, -33)), [0xd0, 0xdf]);
        assert_eq!(packed(|o| msgpack::int(o, -200)), [0xd1, 0xff, 0x38]);
        assert_eq!(packed(|o| msgpack::int(o, -70_000)), [0xd2, 0xff, 0xfe, 0xee, 0x90]);
        assert_eq!(packed(|o| msgpack::int(o, 1 << 40)), [0xcf, 0, 0, 1, 0, 0, 0, 0, 0]);
        assert_eq!(packed(|o| msgpack::int(o, i64::MIN))[0], 0xd3);
        assert_eq!(packed(|o| msgpack::float(o, 0.5)), [0xca, 0x3f, 0, 0, 0]);
        assert_eq!(packed(|o| msgpack::float(o, 0.1)), {
            let mut v = vec![0xcb];
            v.extend_from_slice(&0.1f64.to_be_bytes());
            v
        });
        assert_eq!(packed(|o| msgpack::str(o, "ab")), [0xa2, b'a', b'b']);
        let long = "x".repeat(40);
        assert_eq!(packed(|o| msgpack::str(o, &long))[..2], [0xd9, 40]);
        assert_eq!(packed(|o| msgpack::map_len(o, 3)), [0x83]);
        assert_eq!(packed(|o| msgpack::map_len(o, 16)), [0xde, 0, 16]);
    }

    #[test]
    fn settings_name_the_bad_field() {
        assert!(Groot2Settings::default().validate().is_ok());
        let e = Groot2Settings::loopback(65535).validate().unwrap_err().to_string();
        assert!(e.contains("server_port") && e.contains("65534"), "{e}");
        let e = Groot2Settings {
            blackboard_wait: Duration::ZERO,
            ..Groot2Settings::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(e.contains("blackboard_wait"), "{e}");
    }
}
