//! Blackboards: typed entries in scopes (one per tree/SubTree instance) with BT.CPP's remapping
//! rules (`{key}` remaps, `_autoremap`, `@key` for the root scope), and the script environment.

use std::collections::HashMap;
use std::time::Duration;

use crate::ports::{is_strongly_typed, ParseFn};
use crate::script::{ScriptEnv, ScriptError, ScriptValue};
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
    /// Clock time of the last write.
    pub stamp: Duration,
    /// Scope that owns the entry.
    pub scope: ScopeId,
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
#[derive(Debug, Clone)]
pub struct BlackboardStore {
    pub(crate) scopes: Vec<Scope>,
    pub(crate) entries: Vec<Entry>,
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
            return Some(*id);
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
        if let Some(id) = self.scopes[scope].entries.get(key) {
            return *id;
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
        });
        self.scopes[scope].entries.insert(key.to_string(), id);
        id
    }

    /// Reads `key` as `T`.
    pub fn get<T: PortValue>(&self, scope: ScopeId, key: &str) -> Option<T> {
        self.resolve(scope, key)
            .and_then(|id| T::from_value(&self.entries[id].value))
    }

    /// Writes `key` (creating it with type `T` if needed).
    pub fn set<T: PortValue>(&mut self, scope: ScopeId, key: &str, value: T, now: Duration) {
        let id = match self.resolve(scope, key) {
            Some(id) => id,
            None => self.get_or_create(scope, key, T::TYPE_NAME, Some(crate::value::parse_as::<T>)),
        };
        self.write(id, value, now);
    }

    /// Writes entry `id`.
    pub fn write<T: PortValue>(&mut self, id: EntryId, value: T, now: Duration) {
        let e = &mut self.entries[id];
        value.assign_into(&mut e.value);
        e.sequence_id += 1;
        e.stamp = now;
    }

    /// Writes a raw value into entry `id`.
    pub fn write_value(&mut self, id: EntryId, value: &Value, now: Duration) {
        let e = &mut self.entries[id];
        e.value.assign_from(value);
        e.sequence_id += 1;
        e.stamp = now;
    }

    /// Removes the value of `key` (BT.CPP's `unset`): the entry reads as absent afterwards.
    pub fn unset(&mut self, scope: ScopeId, key: &str) {
        if let Some(id) = self.resolve(scope, key) {
            let e = &mut self.entries[id];
            e.value = Value::Empty;
            e.sequence_id += 1;
        }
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

/// Converts a script value into the type of `entry` (when it is typed).
fn coerce(entry: &Entry, v: ScriptValue) -> Result<Value, String> {
    let plain = match v {
        ScriptValue::Empty => Value::Empty,
        ScriptValue::Bool(b) => Value::Bool(b),
        ScriptValue::Int(i) => Value::Int(i),
        ScriptValue::Double(d) => Value::Double(d),
        ScriptValue::Str(s) => Value::Str(s),
    };
    if !is_strongly_typed(&entry.type_name) {
        return Ok(plain);
    }
    let t = entry.type_name.as_str();
    let bad = |p: &Value| format!("cannot store {:?} into entry `{}` of type {t}", p, entry.key);
    match t {
        "std::string" | "string" => Ok(match plain {
            Value::Str(_) => plain,
            other => Value::Str(other.to_text().unwrap_or_default()),
        }),
        "double" | "float" => match plain {
            Value::Int(i) => Ok(Value::Double(i as f64)),
            Value::Double(_) => Ok(plain),
            Value::Bool(b) => Ok(Value::Double(f64::from(u8::from(b)))),
            ref p => Err(bad(p)),
        },
        "bool" => match plain {
            Value::Bool(_) => Ok(plain),
            Value::Int(i) if i == 0 || i == 1 => Ok(Value::Bool(i == 1)),
            ref p => Err(bad(p)),
        },
        "int" | "unsigned int" | "int64_t" | "uint64_t" | "short" | "unsigned short" | "unsigned char" | "size_t" => {
            match plain {
                Value::Int(_) => Ok(plain),
                Value::Bool(b) => Ok(Value::Int(i64::from(b))),
                Value::Double(d) if d.fract() == 0.0 && d.is_finite() => Ok(Value::Int(d as i64)),
                ref p => Err(bad(p)),
            }
        }
        _ => match (&plain, entry.parse) {
            (Value::Str(s), Some(parse)) => parse(s),
            _ => Err(bad(&plain)),
        },
    }
}

/// The script environment of one node: its scope, the user enums and the clock time.
pub struct ScopeEnv<'a> {
    /// The tree's blackboards.
    pub store: &'a mut BlackboardStore,
    /// The node's scope.
    pub scope: ScopeId,
    /// Registered enums.
    pub enums: &'a HashMap<String, i64>,
    /// Time stamped on writes.
    pub now: Duration,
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
        let value = coerce(&self.store.entries[id], v).map_err(ScriptError::env)?;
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
        Ok(())
    }

    fn enum_value(&self, name: &str) -> Option<i64> {
        self.enums.get(name).copied()
    }
}
