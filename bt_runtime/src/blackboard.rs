//! Blackboards: typed entries in scopes (one per tree/SubTree instance) with BT.CPP's remapping
//! rules (`{key}` remaps, `_autoremap`, `@key` for the root scope), and the script environment.

use std::collections::HashMap;
use std::time::Duration;

use crate::ports::{is_strongly_typed, ParseFn};
use crate::script::{FastEnv, ScriptEnv, ScriptError, ScriptValue, Stored};
use crate::value::{PortValue, Value};

/// Index of a blackboard scope in a tree (0 is the root tree's blackboard).
pub type ScopeId = usize;
/// Index of an entry in a tree's [`BlackboardStore`].
pub type EntryId = usize;

/// One blackboard entry.
#[derive(Debug, Clone)]
pub struct Entry {
    /// Its key in the scope that owns it.
    pub key: String,
    /// Current value.
    pub value: Value,
    /// Type name fixed by the first port (or write) that used it; empty when untyped.
    pub type_name: String,
    /// Literal parser of that type, to convert strings written later.
    pub parse: Option<ParseFn>,
    /// Incremented on every write (BT.CPP's `sequence_id`, used by `WasEntryUpdated`).
    pub sequence_id: u64,
    /// Clock time of the last write (for writes made while ticking: the start of that tick).
    pub stamp: Duration,
    /// Scope that owns the entry.
    pub scope: ScopeId,
    /// Removed by `UnsetBlackboard` (BT.CPP erases the key): the entry reads as absent until
    /// written again (it keeps its index, so ports bound to it stay bound).
    pub unset: bool,
}

/// One blackboard (BT.CPP's `Blackboard`): its own keys plus how it reaches its parent.
#[derive(Debug, Clone, Default)]
pub struct Scope {
    /// Parent blackboard (the tree that instantiated this SubTree).
    pub parent: Option<ScopeId>,
    /// Own entries.
    pub entries: HashMap<String, EntryId>,
    /// `internal key -> external key` (the SubTree's `port="{parent_key}"` attributes).
    pub remap: HashMap<String, String>,
    /// `_autoremap="true"`: unknown non-private keys (`_` prefix is private) go to the parent.
    pub autoremap: bool,
    /// Path of the SubTree instance (empty for the root).
    pub path: String,
}

/// All blackboards of one tree.
#[derive(Debug)]
pub struct BlackboardStore {
    pub(crate) scopes: Vec<Scope>,
    pub(crate) entries: Vec<Entry>,
    /// Unique per store (a clone gets its own): scripts cache entry handles per `(uid, scope)`.
    uid: u64,
}

fn next_store_uid() -> u64 {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
    NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

impl Clone for BlackboardStore {
    fn clone(&self) -> Self {
        BlackboardStore {
            scopes: self.scopes.clone(),
            entries: self.entries.clone(),
            uid: next_store_uid(),
        }
    }
}

impl Default for BlackboardStore {
    fn default() -> Self {
        Self::new()
    }
}

impl BlackboardStore {
    /// A store with the root scope only.
    pub fn new() -> Self {
        BlackboardStore {
            scopes: vec![Scope::default()],
            entries: Vec::new(),
            uid: next_store_uid(),
        }
    }

    /// Adds a child scope (a SubTree's blackboard).
    pub fn add_scope(&mut self, parent: ScopeId, path: String) -> ScopeId {
        self.scopes.push(Scope {
            parent: Some(parent),
            path,
            ..Scope::default()
        });
        self.scopes.len() - 1
    }

    /// Number of scopes (the root tree's and one per SubTree instance).
    pub fn scope_count(&self) -> usize {
        self.scopes.len()
    }

    /// The scope `id`.
    pub fn scope(&self, id: ScopeId) -> &Scope {
        &self.scopes[id]
    }

    pub(crate) fn scope_mut(&mut self, id: ScopeId) -> &mut Scope {
        &mut self.scopes[id]
    }

    /// The entry `id`.
    pub fn entry(&self, id: EntryId) -> &Entry {
        &self.entries[id]
    }

    /// Mutable entry `id`.
    pub fn entry_mut(&mut self, id: EntryId) -> &mut Entry {
        &mut self.entries[id]
    }

    /// Finds the entry `key` seen from `scope` (`@key`, own keys, remapping, autoremap).
    pub fn resolve(&self, scope: ScopeId, key: &str) -> Option<EntryId> {
        if let Some(k) = key.strip_prefix('@') {
            return self.resolve(0, k);
        }
        let s = &self.scopes[scope];
        if let Some(id) = s.entries.get(key) {
            if !self.entries[*id].unset {
                return Some(*id);
            }
        }
        let parent = s.parent?;
        if let Some(ext) = s.remap.get(key) {
            return self.resolve(parent, ext);
        }
        if s.autoremap && !key.starts_with('_') {
            return self.resolve(parent, key);
        }
        None
    }

    /// Finds or creates the entry `key` seen from `scope`; a new entry goes where BT.CPP puts it
    /// (through remapping/autoremap into the parent, `@` into the root).
    pub fn get_or_create(&mut self, scope: ScopeId, key: &str, type_name: &str, parse: Option<ParseFn>) -> EntryId {
        if let Some(k) = key.strip_prefix('@') {
            return self.get_or_create(0, k, type_name, parse);
        }
        if let Some(&id) = self.scopes[scope].entries.get(key) {
            self.entries[id].unset = false;
            return id;
        }
        if let Some(parent) = self.scopes[scope].parent {
            if let Some(ext) = self.scopes[scope].remap.get(key).cloned() {
                return self.get_or_create(parent, &ext, type_name, parse);
            }
            if self.scopes[scope].autoremap && !key.starts_with('_') {
                return self.get_or_create(parent, key, type_name, parse);
            }
        }
        let id = self.entries.len();
        self.entries.push(Entry {
            key: key.to_string(),
            value: Value::Empty,
            type_name: type_name.to_string(),
            parse,
            sequence_id: 0,
            stamp: Duration::ZERO,
            scope,
            unset: false,
        });
        self.scopes[scope].entries.insert(key.to_string(), id);
        id
    }

    /// Creates (or returns) entry `key` in `scope` itself, bypassing remapping (SubTree literals).
    pub fn create_local(&mut self, scope: ScopeId, key: &str) -> EntryId {
        if let Some(id) = self.scopes[scope].entries.get(key) {
            return *id;
        }
        let id = self.entries.len();
        self.entries.push(Entry {
            key: key.to_string(),
            value: Value::Empty,
            type_name: String::new(),
            parse: None,
            sequence_id: 0,
            stamp: Duration::ZERO,
            scope,
            unset: false,
        });
        self.scopes[scope].entries.insert(key.to_string(), id);
        id
    }

    /// Reads `key` as `T`.
    pub fn get<T: PortValue>(&self, scope: ScopeId, key: &str) -> Option<T> {
        self.resolve(scope, key)
            .and_then(|id| T::from_value(&self.entries[id].value))
    }

    /// Writes `key` (creating it with type `T` if needed). A string written into an entry whose
    /// port declared another type is converted with that type's parser, as BT.CPP's
    /// `Blackboard::set` does (kept as a string when it does not parse).
    pub fn set<T: PortValue>(&mut self, scope: ScopeId, key: &str, value: T, now: Duration) {
        let id = match self.resolve(scope, key) {
            Some(id) => id,
            None => self.get_or_create(scope, key, T::TYPE_NAME, Some(crate::value::parse_as::<T>)),
        };
        let e = &self.entries[id];
        if T::TYPE_NAME == String::TYPE_NAME && is_strongly_typed(&e.type_name) && e.type_name != T::TYPE_NAME {
            if let (Some(parse), Value::Str(s)) = (e.parse, value.clone().into_value()) {
                if let Ok(v) = parse(&s) {
                    self.write_value(id, &v, now);
                    return;
                }
            }
        }
        self.write(id, value, now);
    }

    /// Writes entry `id`.
    pub fn write<T: PortValue>(&mut self, id: EntryId, value: T, now: Duration) {
        let e = &mut self.entries[id];
        value.assign_into(&mut e.value);
        e.sequence_id += 1;
        e.stamp = now;
        e.unset = false;
    }

    /// Writes a raw value into entry `id`.
    pub fn write_value(&mut self, id: EntryId, value: &Value, now: Duration) {
        let e = &mut self.entries[id];
        e.value.assign_from(value);
        e.sequence_id += 1;
        e.stamp = now;
        e.unset = false;
    }

    /// Removes `key` (BT.CPP's `unset`): the entry reads as absent until written again.
    pub fn unset(&mut self, scope: ScopeId, key: &str) {
        if let Some(id) = self.resolve(scope, key) {
            let e = &mut self.entries[id];
            e.value = Value::Empty;
            e.sequence_id += 1;
            e.unset = true;
        }
    }

    /// The keys of `scope` that exist (not unset), with their entries, sorted by key.
    pub fn scope_entries(&self, scope: ScopeId) -> Vec<(&str, &Entry)> {
        let mut out: Vec<(&str, &Entry)> = self.scopes[scope]
            .entries
            .iter()
            .filter(|(_, id)| !self.entries[**id].unset)
            .map(|(k, id)| (k.as_str(), &self.entries[*id]))
            .collect();
        out.sort_by(|a, b| a.0.cmp(b.0));
        out
    }

    /// `(key, value as text)` of the non-empty entries of `scope`, sorted by key.
    pub fn text_entries(&self, scope: ScopeId) -> Vec<(String, String)> {
        let mut out: Vec<(String, String)> = self.scopes[scope]
            .entries
            .iter()
            .filter_map(|(k, id)| self.entries[*id].value.to_text().map(|t| (k.clone(), t)))
            .collect();
        out.sort();
        out
    }
}

/// Converts a stored value for a script.
#[inline]
pub fn value_to_script(v: &Value) -> ScriptValue {
    match v {
        Value::Empty => ScriptValue::Empty,
        Value::Bool(b) => ScriptValue::Bool(*b),
        Value::Int(i) => ScriptValue::Int(*i),
        Value::Double(d) => ScriptValue::Double(*d),
        Value::Str(s) => ScriptValue::Str(s.clone()),
        Value::Any(a) => ScriptValue::Str(a.to_text()),
    }
}

/// The script environment of one node: its scope, the user enums and the time stamped on
/// writes (the tick's start: the clock is not read per evaluation).
pub struct ScopeEnv<'a> {
    /// The tree's blackboards.
    pub store: &'a mut BlackboardStore,
    /// The node's scope.
    pub scope: ScopeId,
    /// Registered enums.
    pub enums: &'a HashMap<String, i64>,
    /// Stamps writes.
    pub now: Duration,
}

impl ScopeEnv<'_> {
    /// Stores a value the evaluator already converted (BT.CPP's rules live in `script/eval.rs`).
    #[inline]
    fn write_entry(&mut self, id: EntryId, v: ScriptValue) -> Result<(), ScriptError> {
        if matches!(v, ScriptValue::Empty) {
            // `:=` creating the entry before its right side is evaluated: no write yet.
            self.store.entries[id].unset = false;
            return Ok(());
        }
        let value = match v {
            ScriptValue::Empty => Value::Empty,
            ScriptValue::Bool(b) => Value::Bool(b),
            ScriptValue::Int(i) => Value::Int(i),
            ScriptValue::Double(d) => Value::Double(d),
            ScriptValue::Str(s) => Value::Str(s),
        };
        let e = &mut self.store.entries[id];
        match (&mut e.value, value) {
            (Value::Str(dst), Value::Str(src)) => {
                dst.clear();
                dst.push_str(&src);
            }
            (slot, value) => *slot = value,
        }
        e.sequence_id += 1;
        e.stamp = self.now;
        e.unset = false;
        Ok(())
    }
}

impl ScriptEnv for ScopeEnv<'_> {
    fn get(&self, key: &str) -> Option<ScriptValue> {
        self.store
            .resolve(self.scope, key)
            .map(|id| value_to_script(&self.store.entries[id].value))
    }

    fn set(&mut self, key: &str, v: ScriptValue) -> Result<(), ScriptError> {
        let id = match self.store.resolve(self.scope, key) {
            Some(id) => id,
            None => self.store.get_or_create(self.scope, key, "", None),
        };
        self.write_entry(id, v)
    }

    #[inline]
    fn enum_value(&self, name: &str) -> Option<i64> {
        if self.enums.is_empty() {
            return None;
        }
        self.enums.get(name).copied()
    }

    fn entry_is_typed(&self, key: &str) -> bool {
        self.store
            .resolve(self.scope, key)
            .is_some_and(|id| is_strongly_typed(&self.store.entries[id].type_name))
    }

    fn store_converted(&mut self, key: &str, s: &str) -> Option<Result<(), ScriptError>> {
        let id = self.store.resolve(self.scope, key)?;
        let e = &self.store.entries[id];
        let parse = e.parse.filter(|_| is_strongly_typed(&e.type_name))?;
        Some(match parse(s) {
            Ok(v) => {
                let now = self.now;
                self.store.write_value(id, &v, now);
                Ok(())
            }
            Err(m) => Err(ScriptError::env(format!(
                "cannot convert the string '{s}' for entry '{key}' of type {}: {m}",
                e.type_name
            ))),
        })
    }

    #[inline]
    fn resolution_owner(&self) -> Option<u64> {
        // Scopes are fewer than 2^16 (a tree has at most 65,534 nodes).
        Some((self.store.uid << 16) | self.scope as u64)
    }

    fn resolve_handle(&self, key: &str) -> Option<u32> {
        self.store
            .resolve(self.scope, key)
            .and_then(|id| u32::try_from(id).ok())
    }

    #[inline]
    fn get_by_handle(&self, handle: u32) -> Option<ScriptValue> {
        self.store
            .entries
            .get(handle as usize)
            .filter(|e| !e.unset)
            .map(|e| value_to_script(&e.value))
    }

    #[inline]
    fn set_by_handle(&mut self, handle: u32, key: &str, v: ScriptValue) -> Result<(), ScriptError> {
        if (handle as usize) < self.store.entries.len() {
            self.write_entry(handle as usize, v)
        } else {
            self.set(key, v)
        }
    }
}

impl FastEnv for ScopeEnv<'_> {
    #[inline]
    fn stored(&self, handle: u32) -> Option<Stored> {
        let e = self.store.entries.get(handle as usize)?;
        if e.unset {
            return None;
        }
        match e.value {
            Value::Empty => Some(Stored::Empty),
            Value::Bool(b) => Some(Stored::Bool(b)),
            Value::Int(i) => Some(Stored::Int(i)),
            Value::Double(d) => Some(Stored::Double(d)),
            Value::Str(_) | Value::Any(_) => None,
        }
    }

    #[inline]
    fn write_stored(&mut self, handle: u32, v: Stored) {
        let now = self.now;
        if let Some(e) = self.store.entries.get_mut(handle as usize) {
            e.value = match v {
                Stored::Empty => Value::Empty,
                Stored::Bool(b) => Value::Bool(b),
                Stored::Int(i) => Value::Int(i),
                Stored::Double(d) => Value::Double(d),
            };
            e.sequence_id += 1;
            e.stamp = now;
            e.unset = false;
        }
    }
}
