//! A BehaviorTree.CPP v4-compatible behavior tree engine in plain Rust (no ROS, no async runtime).
//!
//! Trees are written in BT.CPP's XML (`<root BTCPP_format="4">`, Nav2's trees, Groot2's files),
//! loaded and checked completely before anything runs (every error as `file:line:column:
//! message`), then ticked with the same meaning as BT.CPP 4, tick for tick.
//!
//! # Using it
//!
//! ```
//! use bt_runtime::{Factory, NodeStatus, ports::{input_port, output_port, PortSpec}};
//!
//! let mut factory = Factory::new(); // built-in catalogue
//! const PORTS: &[PortSpec] = &[input_port::<i32>("a"), output_port::<i32>("twice")];
//! factory.register_sync_action("Double", PORTS, |ctx| {
//!     let a: i32 = ctx.get_input("a")?;
//!     ctx.set_output("twice", 2 * a)?;
//!     Ok(NodeStatus::Success)
//! });
//! let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="Main">
//!   <Sequence><Double a="21" twice="{x}"/><ScriptCondition code="x == 42"/></Sequence>
//! </BehaviorTree></root>"#;
//! let mut tree = factory.create_tree_from_text(xml, None).unwrap();
//! assert_eq!(tree.tick_once().unwrap(), NodeStatus::Success);
//! assert_eq!(tree.get::<i32>("x"), Some(42));
//! ```
//!
//! Stateful actions implement [`StatefulAction`] (`on_start`/`on_running`/`on_halted`, as BT.CPP's
//! `StatefulActionNode`); actions that wait on a future implement [`AsyncAction`]: the future is
//! polled once per tick with a no-op waker, so the tick never blocks and no runtime is needed
//! (a tokio `JoinHandle` or a ROS action goal future works the same way).
//!
//! # Tick semantics (BT.CPP 4's `executeTick`)
//!
//! For every node ticked by its parent:
//! 1. Pre-conditions, only while the node is IDLE, in this order: `_failureIf` true → FAILURE,
//!    `_successIf` true → SUCCESS, `_skipIf` true → SKIPPED, `_while` false → SKIPPED; the node's
//!    own tick is not called. While RUNNING only `_while` is checked: false halts the node and
//!    returns SKIPPED.
//! 2. Otherwise the node's `tick`. IDLE is an error; RUNNING from a synchronous action or
//!    condition is an error.
//! 3. If the result is SUCCESS or FAILURE: `_onSuccess` / `_onFailure`, then `_post`.
//! 4. The status is stored, except SKIPPED: a skipped node stays IDLE; its parent sees SKIPPED.
//! 5. A decorator (and SubTree) whose child completed resets the child to IDLE.
//! 6. The root: a completed root is reset to IDLE after the tick ([`Tree::tick_once`]).
//!
//! # Halting rules
//!
//! * H1 — *halting a node halts its RUNNING children*: halt = the node's own `halt` (stateful
//!   actions get `on_halted` only if they were RUNNING), then every child that is RUNNING is halted
//!   (recursively) and every child is reset to IDLE, then the node becomes IDLE, then its
//!   `_onHalted` script runs.
//! * H2 — *resetting a child* (`halt_child`): a RUNNING child is halted (H1); a completed child is
//!   only set to IDLE (no `on_halted`, no `_onHalted`).
//! * H3 — *completion resets children*: Sequence, Fallback, Parallel, ParallelAll, IfThenElse,
//!   WhileDoElse, Switch, RoundRobin, PipelineSequence, RecoveryNode reset all their children when
//!   they return SUCCESS or FAILURE (SequenceWithMemory on FAILURE resets only the failed child
//!   and the later ones, keeping its position).
//! * H4 — *reactive nodes re-tick earlier children and halt the others*: ReactiveSequence and
//!   ReactiveFallback tick from the first child on every tick; when a child returns RUNNING every
//!   other child is reset (so a later running child is halted when an earlier child changes the
//!   outcome; earlier completed children go back to IDLE).
//! * H5 — *switching branches halts the old branch*: WhileDoElse halts the branch not taken;
//!   Switch halts the running case when the variable selects another one.
//! * H6 — *time limits halt*: Timeout halts its RUNNING child once `msec` elapsed and returns
//!   FAILURE; `_while` becoming false halts the node (H1) and returns SKIPPED.
//! * H7 — *halting the tree* ([`Tree::halt`]) halts the root (H1).
//!
//! Each rule has cases in `tests/conformance/`.
//!
//! # Blackboards and ports
//!
//! Every tree instance has a blackboard scope; `<SubTree>` creates a child scope whose attributes
//! remap `port="{parent_key}"`, set literals, or share everything with `_autoremap="true"` (keys
//! starting with `_` stay private); `@key` always names the root tree's blackboard. Ports are
//! declared as static [`ports::PortSpec`] lists (name, direction, type, default, description);
//! literals are parsed at load time through [`PortValue`], which users implement for their own
//! types. When the tree is built, two strongly typed ports sharing an entry must agree on its
//! type (an entry first typed `std::string` accepts any), across SubTree remappings.
//!
//! # Observers
//!
//! [`TreeObserver::on_transition`] is called for every status change `(timestamp, uid, path,
//! prev, new)`; [`Tree::nodes`] lists the nodes in depth-first order with uids, parents, children,
//! IDs, kinds and XML attributes (what BT.CPP's FileLogger2 header needs). [`loggers::TextLogger`]
//! prints transitions; [`loggers::FileLogger2`] writes `.btlog` files; `loggers::Groot2Publisher`
//! (cargo feature `groot2`, on by default) serves Groot2's live monitoring over ZeroMQ on its own
//! thread, leaving the tick runtime-free; [`Tree::to_xml`] and
//! [`loggers::tree_xml`] write the built tree back as XML.
//!
//! # Wake-up and tick options
//!
//! A node may ask for the tree to be ticked again at once ([`TickContext::emit_wake_up_signal`],
//! BT.CPP's `emitWakeUpSignal`): `Repeat` and `RetryUntilSuccessful` between cycles,
//! `SequenceWithMemory`, `AsyncSequence` and `AsyncFallback` between children that completed in
//! one tick, an async action that finished. [`Tree::tick_once`] is BT.CPP's `tickOnce` (it
//! re-ticks while RUNNING and woken, at most [`TreeSettings::max_wake_up_reticks`] times, so an
//! endless `Repeat` runs across calls instead of inside one); [`Tree::tick_exactly_once`] is
//! `tickExactlyOnce`.
//!
//! # Agreement with BT.CPP, and the differences
//!
//! `tests/differential/` holds ~300 cases recorded on BehaviorTree.CPP 4.10.0 (every built-in
//! node, port conversions, every scripting operator, halting rules, wake-up, SubTree remapping),
//! which `tests/differential.rs` replays: statuses, transitions, blackboards and counters agree.
//! Scripts follow BT.CPP's value model (numbers from operators are doubles, `true` is 1.0,
//! doubles print `%f`-style in strings, `1/0` is `inf`; see `script/eval.rs`). BT.CPP behaviour
//! that can be switched off is in [`TreeSettings`] (default: as BT.CPP). Deliberate differences:
//!
//! * No threads/timers: Delay, Timeout, Sleep and RateController compare the injected [`Clock`]
//!   at each tick (a timeout is noticed at the first tick after it expired).
//! * `tick_once` bounds its wake-up re-ticks ([`TreeSettings::max_wake_up_reticks`]); BT.CPP's
//!   `tickOnce` of `<Repeat num_cycles="-1">` over a synchronous child never returns.
//! * Load-time errors where BT.CPP fails on the first tick: a required port left out, a literal
//!   its port type cannot read, a script that does not parse.
//! * IfThenElse / WhileDoElse whose condition is SKIPPED return SKIPPED (BT.CPP throws).
//! * Errors BT.CPP throws while ticking are returned as [`TickError`].
//! * A SubTree port remapped to `{@key}` reaches the root blackboard, as BT.CPP documents; BT.CPP
//!   4.10 itself creates a parent-scope entry named `@key`.
//! * `SetBlackboard` of a status name into a `BT::NodeStatus` entry stores the status (BT.CPP
//!   4.10 throws a type mismatch).

pub mod action;
pub mod blackboard;
pub mod clock;
pub mod error;
pub mod factory;
pub mod loggers;
pub mod model;
pub mod nodes;
pub mod observer;
pub mod ports;
pub mod script;
pub mod status;
pub mod tree;
pub mod tree_xml;
pub mod value;
pub mod xml;

pub use action::{AsyncAction, BoxFuture, FnNode, FutureAction, Started, Stateful, StatefulAction};
pub use blackboard::{BlackboardStore, Entry, EntryId, ScopeId};
pub use clock::{Clock, ManualClock, SystemClock};
pub use error::{Diagnostic, LoadError, Severity, TickError};
pub use factory::{BuildInfo, Factory};
pub use model::{NodeModel, PortModel};
pub use observer::{NodeInfo, Transition, TransitionRecorder, TreeObserver};
pub use ports::{PortDirection, PortSpec, PortType};
pub use status::{NodeKind, NodeStatus};
pub use tree::{ObserverId, TickContext, Tree, TreeNode, TreeSettings};
pub use value::{PortValue, SharedQueue, Value};
pub use xml::loader::{LoaderSettings, Project, SettingsError};
