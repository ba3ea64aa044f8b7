//! The instantiated tree: an arena of nodes, the tick/halt engine with BT.CPP 4's rules
//! (pre/post conditions, decorator child reset, halting), and the [`TickContext`] nodes use.

use std::sync::Arc;
use std::time::Duration;

use crate::blackboard::{BlackboardStore, EntryId, ScopeEnv, ScopeId};
use crate::clock::Clock;
use crate::error::TickError;
use crate::observer::{NodeInfo, TreeObserver};
use crate::ports::PortDirection;
use crate::script::{Program, ScriptValue};
use crate::status::{NodeKind, NodeStatus};
use crate::value::{PortValue, Value};

/// The behaviour of one node. Leaves implement `tick`; control nodes and decorators also tick
/// their children through the [`TickContext`].
///
/// `halt` resets the node's own state; the engine then halts its RUNNING children, resets every
/// child to IDLE, sets the node IDLE and runs its `_onHalted` script (see the crate docs).
pub trait TreeNode: Send {
    /// One tick. Must not return IDLE.
    fn tick(&mut self, ctx: &mut TickContext<'_>) -> Result<NodeStatus, TickError>;
    /// Called when the node is halted while RUNNING (or reset by its parent after completing).
    fn halt(&mut self, _ctx: &mut TickContext<'_>) {}
}

/// Where a port's value comes from.
#[derive(Debug, Clone)]
pub enum PortSource {
    /// A literal from the XML (or the port default), parsed with the port's type.
    Literal(Value),
    /// A blackboard entry (`{key}`).
    Entry(EntryId),
}

/// A port of an instantiated node.
#[derive(Debug, Clone)]
pub struct PortBinding {
    /// Port name.
    pub name: String,
    /// Direction.
    pub direction: PortDirection,
    /// Literal or entry.
    pub source: PortSource,
}

/// Index of a pre-condition script in [`Slot::pre`]: BT.CPP's evaluation order.
pub(crate) const PRE_NAMES: [&str; 4] = ["_failureIf", "_successIf", "_skipIf", "_while"];
/// Index of a post-condition script in [`Slot::post`].
pub(crate) const POST_NAMES: [&str; 4] = ["_onHalted", "_onFailure", "_onSuccess", "_post"];

/// [`Slot::flags`]: a synchronous action or condition (RUNNING is an error).
pub(crate) const SYNC_LEAF: u8 = 1;
/// [`Slot::flags`]: a decorator or SubTree (its completed child is reset after its tick).
pub(crate) const RESETS_CHILD: u8 = 2;
/// [`Slot::flags`]: has pre-condition scripts ([`Conditions::pre`]).
pub(crate) const HAS_PRE: u8 = 4;
/// [`Slot::flags`]: has post-condition scripts ([`Conditions::post`]).
pub(crate) const HAS_POST: u8 = 8;

/// One node of the arena: the part a tick reads and writes, kept small so a tick walks
/// compact memory (names, ports and XML are in [`SlotInfo`]).
pub(crate) struct Slot {
    pub behavior: Option<Box<dyn TreeNode>>,
    /// The node's scripts, when it has `_skipIf`, `_post`, ... attributes.
    pub conditions: Option<Box<Conditions>>,
    /// Its children are `Core::children[first_child..first_child + child_count]`.
    pub first_child: u32,
    pub child_count: u32,
    pub scope: u32,
    pub status: NodeStatus,
    /// [`SYNC_LEAF`], [`RESETS_CHILD`], [`HAS_PRE`], [`HAS_POST`].
    pub flags: u8,
}

impl Slot {
    /// An IDLE node without children yet (`Core::children` is filled once the tree is built).
    pub(crate) fn new(
        behavior: Option<Box<dyn TreeNode>>,
        conditions: Option<Box<Conditions>>,
        scope: ScopeId,
        flags: u8,
    ) -> Self {
        Slot {
            behavior,
            conditions,
            first_child: 0,
            child_count: 0,
            scope: scope as u32,
            status: NodeStatus::Idle,
            flags,
        }
    }
}

/// The pre- and post-condition scripts of a node, in BT.CPP's order ([`PRE_NAMES`],
/// [`POST_NAMES`]).
#[derive(Default)]
pub(crate) struct Conditions {
    pub pre: [Option<Program>; 4],
    pub post: [Option<Program>; 4],
}

/// What the loggers, ports and error messages know of a node (not touched by a plain tick).
pub(crate) struct SlotInfo {
    pub uid: u16,
    pub name: String,
    pub id: String,
    pub path: String,
    pub kind: NodeKind,
    pub parent: Option<usize>,
    pub ports: Vec<PortBinding>,
    pub subtree_id: Option<String>,
    pub attributes: Vec<(String, String)>,
}

pub(crate) struct Core {
    pub slots: Vec<Slot>,
    /// [`SlotInfo`] of each slot (same index).
    pub info: Vec<SlotInfo>,
    /// The child lists of all slots, one after the other.
    pub children: Vec<u32>,
    pub store: BlackboardStore,
    pub clock: Arc<dyn Clock>,
    pub enums: Arc<std::collections::HashMap<String, i64>>,
    pub observers: Vec<Option<Box<dyn TreeObserver>>>,
    /// Number of node ticks executed so far (every `execute_tick`, pre-conditions included).
    pub executed: u64,
    /// Number of root ticks ([`Tree::tick_once`]) started so far.
    pub root_ticks: u64,
    /// A node asked for the tree to be ticked again at once (BT.CPP's `emitWakeUpSignal`); taken
    /// by [`Tree::tick_once`] (and by [`Tree::take_wake_up`] for a caller that sleeps between
    /// ticks).
    pub wake_up: bool,
    /// Run-time settings.
    pub settings: TreeSettings,
    /// Clock time at the start of the current root tick: the stamp of blackboard writes made
    /// during it (one clock read per tick instead of one per write).
    pub tick_time: Duration,
}

/// Run-time settings of a [`Tree`]: the tick loop's limit and the BT.CPP behaviours that can be
/// switched off (each defaults to what BT.CPP 4.10 does). Set for new trees with
/// [`crate::Factory::set_tree_settings`], or on a tree with [`Tree::set_tree_settings`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TreeSettings {
    /// Most re-ticks of the root within one [`Tree::tick_once`] after nodes emitted a wake-up
    /// signal (a `Repeat` or `RetryUntilSuccessful` between cycles, `SequenceWithMemory`,
    /// `AsyncSequence` and `AsyncFallback` between children, an async action that finished).
    /// BT.CPP re-ticks without limit, so `<Repeat num_cycles="-1">` over a synchronous child never
    /// returns from its `tickOnce`; here `tick_once` returns RUNNING after this many re-ticks and
    /// the loop goes on at the next call. Trees that settle within the limit behave exactly as in
    /// BT.CPP. Allowed: any value; 0 makes `tick_once` the same as [`Tree::tick_exactly_once`].
    pub max_wake_up_reticks: u32,
    /// `SetBlackboard` writing a string into an existing entry that has no declared type (one a
    /// script created, or an untyped port's) leaves the entry empty, as BT.CPP 4.10 does (it
    /// parses the string with the entry's type, and an untyped entry's parser yields nothing).
    /// `false` stores the string. Default `true` (BT.CPP).
    pub set_blackboard_empties_untyped_entries: bool,
}

impl Default for TreeSettings {
    fn default() -> Self {
        TreeSettings {
            max_wake_up_reticks: 1000,
            set_blackboard_empties_untyped_entries: true,
        }
    }
}

/// Handle returned by [`Tree::add_observer`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObserverId(usize);

/// An instantiated behavior tree. Not tied to any runtime: call [`Tree::tick_once`] from a loop,
/// a timer or a tokio task.
pub struct Tree {
    pub(crate) core: Core,
    pub(crate) main_tree_id: String,
    /// Models of the node IDs used (for [`Tree::to_xml`]).
    pub(crate) models: Vec<crate::model::NodeModel>,
}

impl std::fmt::Debug for Tree {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Tree")
            .field("main_tree_id", &self.main_tree_id)
            .field("nodes", &self.core.slots.len())
            .finish()
    }
}

impl Core {
    #[cold]
    #[inline(never)]
    fn notify(&mut self, i: usize, prev: NodeStatus, new: NodeStatus) {
        let ts = self.clock.now();
        let s = &self.info[i];
        for o in self.observers.iter_mut().flatten() {
            o.on_transition(ts, s.uid, &s.path, prev, new);
        }
    }

    #[inline]
    pub(crate) fn set_status(&mut self, i: usize, new: NodeStatus) {
        let slot = &mut self.slots[i];
        let prev = slot.status;
        if prev != new {
            slot.status = new;
            if !self.observers.is_empty() {
                self.notify(i, prev, new);
            }
        }
    }

    /// Child `k` of node `i`.
    #[inline]
    pub(crate) fn child(&self, i: usize, k: usize) -> usize {
        self.children_of(i)[k] as usize
    }

    /// The children of node `i`.
    #[inline]
    pub(crate) fn children_of(&self, i: usize) -> &[u32] {
        let s = &self.slots[i];
        let first = s.first_child as usize;
        &self.children[first..first + s.child_count as usize]
    }

    /// Evaluates a script of node `i` in the node's blackboard scope; errors name the node.
    fn eval_in_scope<T>(
        &mut self,
        i: usize,
        eval: impl FnOnce(&mut ScopeEnv<'_>) -> Result<T, crate::script::ScriptError>,
    ) -> Result<T, TickError> {
        let mut env = ScopeEnv {
            store: &mut self.store,
            scope: self.slots[i].scope as ScopeId,
            enums: &self.enums,
            now: self.tick_time,
        };
        match eval(&mut env) {
            Ok(v) => Ok(v),
            Err(e) => Err(TickError::Script {
                node: self.info[i].path.clone(),
                message: e.to_string(),
            }),
        }
    }

    fn run_script(&mut self, i: usize, program: &Program) -> Result<ScriptValue, TickError> {
        self.eval_in_scope(i, |env| program.run(env))
    }

    fn run_condition(&mut self, i: usize, program: &Program) -> Result<bool, TickError> {
        self.eval_in_scope(i, |env| program.run_condition(env))
    }

    /// Runs pre/post script `k` of node `i` (the node's conditions are taken out and put back
    /// to satisfy the borrow checker without cloning).
    fn with_script<R>(
        &mut self,
        i: usize,
        post: bool,
        k: usize,
        f: impl FnOnce(&mut Core, &Program) -> R,
    ) -> Option<R> {
        let conditions = self.slots[i].conditions.take()?;
        let program = if post { &conditions.post[k] } else { &conditions.pre[k] };
        let r = program.as_ref().map(|p| f(self, p));
        self.slots[i].conditions = Some(conditions);
        r
    }

    fn has_script(&self, i: usize, post: bool, k: usize) -> bool {
        self.slots[i]
            .conditions
            .as_ref()
            .is_some_and(|c| if post { c.post[k].is_some() } else { c.pre[k].is_some() })
    }

    #[inline(never)]
    fn check_preconditions(&mut self, i: usize) -> Result<Option<NodeStatus>, TickError> {
        for k in 0..4 {
            if !self.has_script(i, false, k) {
                continue;
            }
            let status = self.slots[i].status;
            if status == NodeStatus::Idle || status == NodeStatus::Skipped {
                let cond = self
                    .with_script(i, false, k, |c, p| c.run_condition(i, p))
                    .unwrap_or(Ok(false))?;
                if cond {
                    match k {
                        0 => return Ok(Some(NodeStatus::Failure)),
                        1 => return Ok(Some(NodeStatus::Success)),
                        2 => return Ok(Some(NodeStatus::Skipped)),
                        _ => {}
                    }
                } else if k == 3 {
                    return Ok(Some(NodeStatus::Skipped));
                }
            } else if status == NodeStatus::Running && k == 3 {
                let cond = self
                    .with_script(i, false, k, |c, p| c.run_condition(i, p))
                    .unwrap_or(Ok(true))?;
                if !cond {
                    self.halt_node(i);
                    return Ok(Some(NodeStatus::Skipped));
                }
            }
        }
        Ok(None)
    }

    #[inline(never)]
    fn check_postconditions(&mut self, i: usize, status: NodeStatus) -> Result<(), TickError> {
        let k = match status {
            NodeStatus::Success => Some(2),
            NodeStatus::Failure => Some(1),
            _ => None,
        };
        if let Some(k) = k {
            self.with_script(i, true, k, |c, p| c.run_script(i, p)).transpose()?;
        }
        self.with_script(i, true, 3, |c, p| c.run_script(i, p)).transpose()?;
        Ok(())
    }

    #[cold]
    #[inline(never)]
    fn logic_error(&self, i: usize, message: &str) -> TickError {
        TickError::Logic {
            node: self.info[i].path.clone(),
            message: message.into(),
        }
    }

    /// BT.CPP's `TreeNode::executeTick` (+ `DecoratorNode::executeTick`).
    pub(crate) fn execute_tick(&mut self, i: usize) -> Result<NodeStatus, TickError> {
        self.executed += 1;
        let flags = self.slots[i].flags;
        let pre = if flags & HAS_PRE != 0 {
            self.check_preconditions(i)?
        } else {
            None
        };
        let new = match pre {
            Some(s) => s,
            None => {
                let Some(mut behavior) = self.slots[i].behavior.take() else {
                    return Err(self.logic_error(i, "ticked while already being ticked"));
                };
                let r = behavior.tick(&mut TickContext { core: self, node: i });
                self.slots[i].behavior = Some(behavior);
                let s = r?;
                if s == NodeStatus::Idle {
                    return Err(self.logic_error(i, "tick() returned IDLE"));
                }
                if s == NodeStatus::Running && flags & SYNC_LEAF != 0 {
                    return Err(self.logic_error(i, "a synchronous action or condition must never return RUNNING"));
                }
                s
            }
        };
        if flags & HAS_POST != 0 && new.is_completed() {
            self.check_postconditions(i, new)?;
        }
        if new != NodeStatus::Skipped {
            self.set_status(i, new);
        }
        if flags & RESETS_CHILD != 0 && self.slots[i].child_count > 0 {
            let c = self.child(i, 0);
            if self.slots[c].status.is_completed() {
                self.set_status(c, NodeStatus::Idle);
            }
        }
        Ok(new)
    }

    /// BT.CPP's `haltNode`: the node's own `halt`, then its children, IDLE, then `_onHalted`.
    pub(crate) fn halt_node(&mut self, i: usize) {
        if let Some(mut behavior) = self.slots[i].behavior.take() {
            behavior.halt(&mut TickContext { core: self, node: i });
            self.slots[i].behavior = Some(behavior);
        }
        for k in 0..self.slots[i].child_count as usize {
            let c = self.child(i, k);
            self.reset_child(c);
        }
        self.set_status(i, NodeStatus::Idle);
        // BT.CPP lets a throwing _onHalted escape halt(); here its error is dropped.
        if self.slots[i].flags & HAS_POST != 0 {
            let _ = self.with_script(i, true, 0, |c, p| c.run_script(i, p));
        }
    }

    /// BT.CPP's `haltChild`: halt if RUNNING, then reset to IDLE.
    #[inline]
    pub(crate) fn reset_child(&mut self, c: usize) {
        if self.slots[c].status == NodeStatus::Running {
            self.halt_node(c);
        }
        self.set_status(c, NodeStatus::Idle);
    }
}

/// What a node sees while it is ticked or halted: its children, ports, blackboard and the clock.
pub struct TickContext<'a> {
    pub(crate) core: &'a mut Core,
    pub(crate) node: usize,
}

impl TickContext<'_> {
    fn info(&self) -> &SlotInfo {
        &self.core.info[self.node]
    }

    /// The node's current status (its status before this tick, until it changes it).
    #[inline]
    pub fn status(&self) -> NodeStatus {
        self.core.slots[self.node].status
    }
    /// BT.CPP's `setStatus(RUNNING)` at the start of a control node's tick (observers see it).
    #[inline]
    pub fn set_running(&mut self) {
        self.core.set_status(self.node, NodeStatus::Running);
    }
    /// Instance name.
    pub fn name(&self) -> &str {
        &self.info().name
    }
    /// Full path (`Main/Sub/MyAction::7`).
    pub fn path(&self) -> &str {
        &self.info().path
    }
    /// Registration ID.
    pub fn registration_id(&self) -> &str {
        &self.info().id
    }
    /// Number of children.
    #[inline]
    pub fn child_count(&self) -> usize {
        self.core.slots[self.node].child_count as usize
    }
    /// Ticks child `k` (BT.CPP's `executeTick`).
    #[inline]
    pub fn tick_child(&mut self, k: usize) -> Result<NodeStatus, TickError> {
        let c = self.core.child(self.node, k);
        self.core.execute_tick(c)
    }
    /// Status of child `k`.
    #[inline]
    pub fn child_status(&self, k: usize) -> NodeStatus {
        self.core.slots[self.core.child(self.node, k)].status
    }
    /// Halts child `k` if RUNNING, then resets it to IDLE (BT.CPP's `haltChild`).
    #[inline]
    pub fn halt_child(&mut self, k: usize) {
        let c = self.core.child(self.node, k);
        self.core.reset_child(c);
    }
    /// [`TickContext::halt_child`] for every child (BT.CPP's `resetChildren`/`haltChildren`).
    #[inline]
    pub fn halt_children(&mut self) {
        self.halt_children_from(0);
    }
    /// [`TickContext::halt_child`] for children `first..`.
    pub fn halt_children_from(&mut self, first: usize) {
        for k in first..self.child_count() {
            self.halt_child(k);
        }
    }
    /// Sets child `k` to IDLE without halting it (Nav2's `child->setStatus(IDLE)`).
    #[inline]
    pub fn reset_child_status(&mut self, k: usize) {
        let c = self.core.child(self.node, k);
        self.core.set_status(c, NodeStatus::Idle);
    }
    /// Clock time.
    pub fn now(&self) -> Duration {
        self.core.clock.now()
    }
    /// Asks for the tree to be ticked again at once (BT.CPP's `emitWakeUpSignal`): an async node
    /// whose work just finished, or a loop yielding between cycles so a reactive parent can check
    /// its conditions. [`Tree::tick_once`] re-ticks the root while RUNNING and woken.
    #[inline]
    pub fn emit_wake_up_signal(&mut self) {
        self.core.wake_up = true;
    }
    /// The tree's run-time settings.
    pub fn settings(&self) -> &TreeSettings {
        &self.core.settings
    }
    /// Number of the root tick in progress (1 for the first [`Tree::tick_once`]): lets a node tell
    /// whether it was also ticked on the previous tree tick.
    pub fn tree_tick(&self) -> u64 {
        self.core.root_ticks
    }
    /// The node's blackboard scope.
    pub fn scope(&self) -> ScopeId {
        self.core.slots[self.node].scope as ScopeId
    }
    /// All blackboards of the tree.
    pub fn blackboard(&self) -> &BlackboardStore {
        &self.core.store
    }
    /// All blackboards of the tree, mutable.
    pub fn blackboard_mut(&mut self) -> &mut BlackboardStore {
        &mut self.core.store
    }
    /// Registered script enums.
    pub fn enums(&self) -> &std::collections::HashMap<String, i64> {
        &self.core.enums
    }

    fn binding(&self, port: &str) -> Option<&PortBinding> {
        self.info().ports.iter().find(|p| p.name == port)
    }

    /// The stored value behind an input port (literal or entry), without conversion.
    pub fn input_value(&self, port: &str) -> Option<&Value> {
        match &self.binding(port)?.source {
            PortSource::Literal(v) => Some(v),
            PortSource::Entry(id) => Some(&self.core.store.entry(*id).value),
        }
    }

    /// The entry bound to a port (`{key}`), if any.
    pub fn port_entry(&self, port: &str) -> Option<EntryId> {
        match &self.binding(port)?.source {
            PortSource::Entry(id) => Some(*id),
            PortSource::Literal(_) => None,
        }
    }

    /// Reads input `port` as `T`: `Ok(None)` when the port is not set or its entry is empty.
    pub fn try_input<T: PortValue>(&self, port: &str) -> Result<Option<T>, TickError> {
        let Some(v) = self.input_value(port) else {
            return Ok(None);
        };
        if v.is_empty() {
            return Ok(None);
        }
        match T::from_value(v) {
            Some(t) => Ok(Some(t)),
            None => Err(TickError::Port {
                node: self.path().to_string(),
                port: port.to_string(),
                message: format!("cannot read {v:?} as {}", T::TYPE_NAME),
            }),
        }
    }

    /// Reads input `port` as `T`; a missing value is an error (BT.CPP's `getInput` failing).
    pub fn get_input<T: PortValue>(&self, port: &str) -> Result<T, TickError> {
        self.try_input(port)?.ok_or_else(|| TickError::MissingInput {
            node: self.path().to_string(),
            port: port.to_string(),
        })
    }

    /// Writes output `port` (which must be bound to `{key}`; a literal output port is an error).
    pub fn set_output<T: PortValue>(&mut self, port: &str, value: T) -> Result<(), TickError> {
        match self.port_entry(port) {
            Some(id) => {
                let e = self.core.store.entry(id);
                // BT.CPP's `Blackboard::set`: an entry keeps the type it was declared with. The
                // load check already refuses two different strong types on one entry, except a
                // `std::string` entry, which BT.CPP accepts at load and refuses here.
                if e.type_name == String::TYPE_NAME
                    && T::TYPE_NAME != String::TYPE_NAME
                    && crate::ports::is_strongly_typed(T::TYPE_NAME)
                {
                    return Err(TickError::Port {
                        node: self.path().to_string(),
                        port: port.to_string(),
                        message: format!(
                            "entry `{}` was declared std::string; a {} cannot be written into it",
                            e.key,
                            T::TYPE_NAME
                        ),
                    });
                }
                let now = self.core.tick_time;
                self.core.store.write(id, value, now);
                Ok(())
            }
            None => Err(TickError::Port {
                node: self.path().to_string(),
                port: port.to_string(),
                message: "output port is not bound to a blackboard entry `{key}`".into(),
            }),
        }
    }

    /// Runs a script in this node's scope.
    pub fn eval_script(&mut self, program: &Program) -> Result<ScriptValue, TickError> {
        self.core.run_script(self.node, program)
    }

    /// Runs a script as a condition.
    pub fn eval_condition(&mut self, program: &Program) -> Result<bool, TickError> {
        self.core.run_condition(self.node, program)
    }

    /// A [`TickError::Node`] for this node.
    pub fn error(&self, message: impl Into<String>) -> TickError {
        TickError::Node {
            node: self.path().to_string(),
            message: message.into(),
        }
    }
}

impl Tree {
    /// BT.CPP's `tickOnce`: ticks the root, then ticks it again at once while it is RUNNING and a
    /// node emitted a wake-up signal (at most [`TreeSettings::max_wake_up_reticks`] times); a
    /// completed root is reset to IDLE afterwards.
    pub fn tick_once(&mut self) -> Result<NodeStatus, TickError> {
        self.tick_root(self.core.settings.max_wake_up_reticks)
    }

    /// BT.CPP's `tickExactlyOnce`: one tick of the root, whatever wake-up signal nodes emit (the
    /// signal stays pending for the next [`Tree::tick_once`]).
    pub fn tick_exactly_once(&mut self) -> Result<NodeStatus, TickError> {
        self.tick_root(0)
    }

    fn tick_root(&mut self, max_reticks: u32) -> Result<NodeStatus, TickError> {
        if self.core.slots.is_empty() {
            return Err(TickError::Logic {
                node: String::new(),
                message: "empty tree".into(),
            });
        }
        let mut reticks = 0;
        let status = loop {
            self.core.root_ticks += 1;
            self.core.tick_time = self.core.clock.now();
            match self.core.execute_tick(0) {
                Ok(NodeStatus::Running) if reticks < max_reticks && std::mem::take(&mut self.core.wake_up) => {
                    reticks += 1;
                }
                other => break other,
            }
        };
        let status = match status {
            Ok(s) if s.is_completed() => {
                self.core.set_status(0, NodeStatus::Idle);
                Ok(s)
            }
            other => other,
        };
        let core = &mut self.core;
        for o in core.observers.iter_mut().flatten() {
            o.after_tick(&core.store);
        }
        status
    }

    /// Takes the pending wake-up signal: a caller that waits between [`Tree::tick_once`] calls
    /// (as BT.CPP's `tickWhileRunning` sleeps) ticks at once when this is true.
    pub fn take_wake_up(&mut self) -> bool {
        std::mem::take(&mut self.core.wake_up)
    }

    /// The tree's run-time settings.
    pub fn tree_settings(&self) -> TreeSettings {
        self.core.settings
    }

    /// Sets the tree's run-time settings.
    pub fn set_tree_settings(&mut self, settings: TreeSettings) {
        self.core.settings = settings;
    }

    /// [`Tree::tick_once`] until the root is not RUNNING or `max_ticks` calls were made (BT.CPP's
    /// `tickWhileRunning` without the sleep); returns the root status after each call.
    pub fn tick_while_running(&mut self, max_ticks: usize) -> Result<Vec<NodeStatus>, TickError> {
        let mut out = Vec::new();
        for _ in 0..max_ticks {
            let s = self.tick_once()?;
            out.push(s);
            if s != NodeStatus::Running {
                break;
            }
        }
        Ok(out)
    }

    /// Halts the whole tree (every RUNNING node is halted, all become IDLE).
    pub fn halt(&mut self) {
        if !self.core.slots.is_empty() {
            self.core.reset_child(0);
        }
    }

    /// Node ticks executed since the tree was built (a measure of work per tree tick).
    pub fn node_ticks(&self) -> u64 {
        self.core.executed
    }

    /// Status of the root.
    pub fn root_status(&self) -> NodeStatus {
        self.core.slots.first().map_or(NodeStatus::Idle, |s| s.status)
    }

    /// ID of the `<BehaviorTree>` at the root.
    pub fn main_tree_id(&self) -> &str {
        &self.main_tree_id
    }

    /// Number of nodes (SubTree nodes included).
    pub fn node_count(&self) -> usize {
        self.core.slots.len()
    }

    /// Adds an observer called on every status transition.
    pub fn add_observer(&mut self, observer: Box<dyn TreeObserver>) -> ObserverId {
        self.core.observers.push(Some(observer));
        ObserverId(self.core.observers.len() - 1)
    }

    /// Removes an observer and gives it back (to flush or read it).
    pub fn remove_observer(&mut self, id: ObserverId) -> Option<Box<dyn TreeObserver>> {
        let o = self.core.observers.get_mut(id.0)?.take();
        if self.core.observers.iter().all(Option::is_none) {
            self.core.observers.clear();
        }
        o
    }

    /// The nodes in depth-first order (the root first), with uids and structure.
    pub fn nodes(&self) -> impl Iterator<Item = NodeInfo<'_>> + '_ {
        (0..self.core.slots.len()).map(move |i| self.node_info(i))
    }

    fn node_info(&self, i: usize) -> NodeInfo<'_> {
        let s = &self.core.info[i];
        NodeInfo {
            uid: s.uid,
            parent_uid: s.parent.map(|p| self.core.info[p].uid),
            children_uids: self
                .core
                .children_of(i)
                .iter()
                .map(|&c| self.core.info[c as usize].uid)
                .collect(),
            name: &s.name,
            registration_id: &s.id,
            path: &s.path,
            kind: s.kind,
            status: self.core.slots[i].status,
            subtree_id: s.subtree_id.as_deref(),
            attributes: &s.attributes,
        }
    }

    /// The first node with instance name `name`.
    pub fn find(&self, name: &str) -> Option<NodeInfo<'_>> {
        self.core
            .info
            .iter()
            .position(|s| s.name == name)
            .map(|i| self.node_info(i))
    }

    /// Blackboards of the tree (scope 0 is the root tree's).
    pub fn blackboard(&self) -> &BlackboardStore {
        &self.core.store
    }
    /// Blackboards of the tree, mutable.
    pub fn blackboard_mut(&mut self) -> &mut BlackboardStore {
        &mut self.core.store
    }
    /// Reads `key` of the root blackboard.
    pub fn get<T: PortValue>(&self, key: &str) -> Option<T> {
        self.core.store.get(0, key)
    }
    /// Writes `key` of the root blackboard.
    pub fn set<T: PortValue>(&mut self, key: &str, value: T) {
        let now = self.core.clock.now();
        self.core.store.set(0, key, value, now);
    }
    /// The tree's clock.
    pub fn clock(&self) -> &Arc<dyn Clock> {
        &self.core.clock
    }
}
