//! Instantiation of a checked [`Project`] into a [`Tree`], and the blackboard type check (the same
//! walk without builders): each `{key}` port creates or reuses an entry in its scope, following
//! SubTree remapping, and two strongly typed ports sharing an entry must agree on its type.

use std::collections::HashMap;
use std::fmt::Write;
use std::sync::Arc;

use crate::blackboard::{BlackboardStore, EntryId, ScopeId};
use crate::error::{Diagnostic, LoadError};
use crate::factory::{BuildInfo, Factory};
use crate::ports::{blackboard_key, is_strongly_typed};
use crate::status::NodeKind;
use crate::tree::{
    Conditions, Core, PortBinding, PortSource, Slot, SlotInfo, Tree, HAS_POST, HAS_PRE, POST_NAMES, PRE_NAMES,
    RESETS_CHILD, SYNC_LEAF,
};
use crate::value::{PortValue, Value};
use crate::xml::check::{element_id, is_port_name};
use crate::xml::dom::Element;
use crate::xml::loader::Project;

/// The trees to type-check: `tree_id`, else `main_tree_to_execute`, else the only tree, else every
/// tree that no other tree uses as a SubTree.
pub(crate) fn roots_to_check(project: &Project, tree_id: Option<&str>) -> Vec<String> {
    if let Some(t) = tree_id.map(str::to_string).or_else(|| project.main_tree.clone()) {
        return vec![t];
    }
    if project.trees.len() == 1 {
        return vec![project.trees[0].id.clone()];
    }
    let mut used = std::collections::HashSet::new();
    fn refs(el: &Element, used: &mut std::collections::HashSet<String>) {
        if el.name == "SubTree" {
            if let Some(id) = el.attr("ID") {
                used.insert(id.to_string());
            }
        }
        for c in &el.children {
            refs(c, used);
        }
    }
    for t in &project.trees {
        refs(&t.element, &mut used);
    }
    let roots: Vec<String> = project
        .trees
        .iter()
        .filter(|t| !used.contains(&t.id))
        .map(|t| t.id.clone())
        .collect();
    if roots.is_empty() {
        project.trees.iter().map(|t| t.id.clone()).collect()
    } else {
        roots
    }
}

struct Origin {
    file: usize,
    offset: usize,
    node: String,
}

struct Walker<'a> {
    project: &'a Project,
    models: crate::model::Models<'a>,
    factory: Option<&'a Factory>,
    store: BlackboardStore,
    slots: Vec<Slot>,
    info: Vec<SlotInfo>,
    origins: HashMap<EntryId, Origin>,
    diags: Vec<Diagnostic>,
    ancestors: Vec<String>,
    depth: usize,
    too_big: bool,
}

/// Most nodes of an instantiated tree (uids are `u16`).
pub const MAX_NODES: usize = 65_534;
/// Deepest nesting of an instantiated tree, SubTrees included.
pub const MAX_TOTAL_DEPTH: usize = 256;

/// Literal SubTree remapping values keep a number type, as BT.CPP 4.7+ does.
fn infer_literal(s: &str) -> Value {
    if !s.contains(['.', 'e', 'E']) {
        if let Ok(i) = s.trim().parse::<i64>() {
            return Value::Int(i);
        }
    }
    if let Ok(d) = s.trim().parse::<f64>() {
        if !s.trim().is_empty() && s.trim().chars().all(|c| c.is_ascii_digit() || "+-.eE".contains(c)) {
            return Value::Double(d);
        }
    }
    Value::Str(s.to_string())
}

impl Walker<'_> {
    fn bind_entry(
        &mut self,
        scope: ScopeId,
        key: &str,
        port: &crate::model::PortModel,
        node_id: &str,
        file: usize,
        offset: usize,
    ) -> EntryId {
        let id = self.store.get_or_create(scope, key, &port.type_name, port.parse);
        let entry_type = self.store.entry(id).type_name.clone();
        if let Some(origin) = self.origins.get(&id) {
            let mismatch = is_strongly_typed(&entry_type)
                && is_strongly_typed(&port.type_name)
                && entry_type != port.type_name
                && entry_type != "std::string";
            if mismatch {
                let at = self.project.location(origin.file, origin.offset);
                let msg = format!(
                    "blackboard entry `{key}` has type `{entry_type}` (port of `{}` at {at}) but port `{}` of `{node_id}` expects `{}`",
                    origin.node, port.name, port.type_name
                );
                self.diags.push(self.project.error(file, offset, msg));
            } else if !is_strongly_typed(&entry_type) && is_strongly_typed(&port.type_name) {
                let e = self.store.entry_mut(id);
                e.type_name = port.type_name.clone();
                e.parse = port.parse;
                self.origins.insert(
                    id,
                    Origin {
                        file,
                        offset,
                        node: node_id.to_string(),
                    },
                );
            }
        } else if is_strongly_typed(&port.type_name) || entry_type.is_empty() {
            if !is_strongly_typed(&entry_type) && is_strongly_typed(&port.type_name) {
                let e = self.store.entry_mut(id);
                e.type_name = port.type_name.clone();
                e.parse = port.parse;
            }
            if is_strongly_typed(&port.type_name) {
                self.origins.insert(
                    id,
                    Origin {
                        file,
                        offset,
                        node: node_id.to_string(),
                    },
                );
            }
        }
        id
    }

    fn push_slot(&mut self, slot: Slot, info: SlotInfo) -> usize {
        self.slots.push(slot);
        self.info.push(info);
        self.slots.len() - 1
    }

    fn attributes(el: &Element) -> Vec<(String, String)> {
        el.attrs
            .iter()
            .filter(|a| a.name != "ID")
            .map(|a| (a.name.clone(), a.value.clone()))
            .collect()
    }

    /// The pre/post-condition scripts of `el` and the flags saying which exist.
    fn scripts(el: &Element) -> (Option<Box<Conditions>>, u8) {
        let mut conditions: Option<Box<Conditions>> = None;
        let mut flags = 0;
        for a in &el.attrs {
            if let Some(k) = PRE_NAMES.iter().position(|n| *n == a.name) {
                if let Ok(p) = crate::script::parse(&a.value) {
                    conditions.get_or_insert_with(Box::default).pre[k] = Some(p);
                    flags |= HAS_PRE;
                }
            }
            if let Some(k) = POST_NAMES.iter().position(|n| *n == a.name) {
                if let Ok(p) = crate::script::parse(&a.value) {
                    conditions.get_or_insert_with(Box::default).post[k] = Some(p);
                    flags |= HAS_POST;
                }
            }
        }
        (conditions, flags)
    }

    fn walk(&mut self, el: &Element, scope: ScopeId, prefix: &str, parent: Option<usize>) -> Option<usize> {
        // SubTrees nest documents: bound the total depth and size so a hostile file cannot
        // overflow the stack or expand exponentially.
        if self.slots.len() >= MAX_NODES || self.depth >= MAX_TOTAL_DEPTH {
            if !self.too_big {
                self.too_big = true;
                let what = if self.depth >= MAX_TOTAL_DEPTH {
                    format!("the tree is nested deeper than {MAX_TOTAL_DEPTH} levels (counting SubTrees)")
                } else {
                    format!("the tree has more than {MAX_NODES} nodes once SubTrees are expanded")
                };
                let d = self.project.error(el.file, el.offset, what);
                self.diags.push(d);
            }
            return None;
        }
        self.depth += 1;
        let r = self.walk_inner(el, scope, prefix, parent);
        self.depth -= 1;
        r
    }

    fn walk_inner(&mut self, el: &Element, scope: ScopeId, prefix: &str, parent: Option<usize>) -> Option<usize> {
        let id = element_id(el)?.to_string();
        let name = el.attr("name").map_or_else(|| id.clone(), str::to_string);
        let index = self.slots.len();
        let uid = u16::try_from(index + 1).unwrap_or(u16::MAX);
        let mut path = String::with_capacity(prefix.len() + name.len() + 7);
        path.push_str(prefix);
        path.push_str(&name);
        if name == id || (el.name == "SubTree" && el.attr("name").is_none()) {
            let _ = write!(path, "::{uid}");
        }
        let conditions = Self::scripts(el);
        if el.name == "SubTree" {
            return self.subtree(el, &id, name, path, scope, parent, conditions);
        }
        let model = self.models.get(&id)?;
        let mut ports = Vec::new();
        for p in &model.ports {
            let (raw, file_offset) = match el.attr_full(&p.name) {
                Some(a) => (Some(a.value.clone()), a.offset),
                None => (p.default.clone(), el.offset),
            };
            let Some(mut raw) = raw else { continue };
            if raw.trim() == "{=}" {
                raw = format!("{{{}}}", p.name);
            }
            let source = if let Some(key) = blackboard_key(&raw) {
                PortSource::Entry(self.bind_entry(scope, key, p, &id, el.file, file_offset))
            } else {
                match p.parse {
                    Some(parse) if !p.script => match parse(&raw) {
                        Ok(v) => PortSource::Literal(v),
                        Err(_) => PortSource::Literal(Value::Str(raw)),
                    },
                    _ => PortSource::Literal(Value::Str(raw)),
                }
            };
            ports.push(PortBinding {
                name: p.name.clone(),
                direction: p.direction,
                source,
            });
        }
        let attributes = Self::attributes(el);
        let mut behavior = None;
        let mut sync_leaf = false;
        if let Some(f) = self.factory {
            if let Some(reg) = f.regs.get(&id) {
                sync_leaf = reg.sync_leaf;
                let info = BuildInfo {
                    name: &name,
                    id: &id,
                    path: &path,
                    attributes: &attributes,
                };
                match (reg.builder)(&info) {
                    Ok(b) => behavior = Some(b),
                    Err(msg) => {
                        let d = self
                            .project
                            .error(el.file, el.offset, format!("cannot create `{id}`: {msg}"));
                        self.diags.push(d);
                    }
                }
            }
        }
        let resets_child = if matches!(model.kind, NodeKind::Decorator) {
            RESETS_CHILD
        } else {
            0
        };
        let flags = conditions.1 | resets_child | if sync_leaf { SYNC_LEAF } else { 0 };
        let slot = Slot::new(behavior, conditions.0, scope, flags);
        let info = SlotInfo {
            uid,
            name,
            id,
            path,
            kind: model.kind,
            parent,
            ports,
            subtree_id: None,
            attributes,
        };
        let me = self.push_slot(slot, info);
        for c in &el.children {
            self.walk(c, scope, prefix, Some(me));
        }
        Some(me)
    }

    #[allow(clippy::too_many_arguments, reason = "the parts of one SubTree element being walked")]
    fn subtree(
        &mut self,
        el: &Element,
        id: &str,
        name: String,
        path: String,
        scope: ScopeId,
        parent: Option<usize>,
        conditions: (Option<Box<Conditions>>, u8),
    ) -> Option<usize> {
        let tree = self.project.tree(id)?;
        if self.ancestors.iter().any(|a| a == id) {
            return None;
        }
        let new_scope = self.store.add_scope(scope, path.clone());
        let mut remaps: Vec<(String, String, usize)> = Vec::new();
        let mut autoremap = false;
        for a in &el.attrs {
            if a.name == "_autoremap" {
                autoremap = matches!(a.value.trim(), "true" | "1" | "True" | "TRUE");
                continue;
            }
            if !is_port_name(&a.name) {
                continue;
            }
            let v = if a.value.trim() == "{=}" {
                format!("{{{}}}", a.name)
            } else {
                a.value.clone()
            };
            remaps.push((a.name.clone(), v, a.offset));
        }
        if let Some(model) = self.project.subtree_model(id) {
            for p in &model.ports {
                if !remaps.iter().any(|(n, _, _)| *n == p.name) && !autoremap {
                    if let Some(d) = &p.default {
                        remaps.push((p.name.clone(), d.clone(), el.offset));
                    }
                }
            }
        }
        self.store.scope_mut(new_scope).autoremap = autoremap;
        let now = self.factory.map_or(std::time::Duration::ZERO, |f| f.clock.now());
        for (port, value, _) in &remaps {
            if let Some(key) = blackboard_key(value) {
                self.store
                    .scope_mut(new_scope)
                    .remap
                    .insert(port.clone(), key.to_string());
            }
        }
        for (port, value, attr_offset) in &remaps {
            if blackboard_key(value).is_none() {
                let eid = self.store.create_local(new_scope, port);
                let literal = infer_literal(value);
                // BT.CPP 4.7+ types the entry of a number literal (`int`, `double`), so a port of
                // another strong type on it is a load error.
                let typed: Option<(&str, crate::ports::ParseFn)> = match literal {
                    Value::Int(_) => Some((i32::TYPE_NAME, crate::value::parse_as::<i32>)),
                    Value::Double(_) => Some((f64::TYPE_NAME, crate::value::parse_as::<f64>)),
                    _ => None,
                };
                if let Some((ty, parse)) = typed {
                    let e = self.store.entry_mut(eid);
                    e.type_name = ty.to_string();
                    e.parse = Some(parse);
                    self.origins.insert(
                        eid,
                        Origin {
                            file: el.file,
                            offset: *attr_offset,
                            node: format!("the literal `{port}=\"{value}\"` of SubTree `{id}`"),
                        },
                    );
                }
                self.store.write_value(eid, &literal, now);
            }
        }
        let attributes = Self::attributes(el);
        let behavior: Option<Box<dyn crate::tree::TreeNode>> = self
            .factory
            .map(|_| Box::new(crate::nodes::decorators::subtree::SubTreeNode) as Box<dyn crate::tree::TreeNode>);
        let slot = Slot::new(behavior, conditions.0, scope, conditions.1 | RESETS_CHILD);
        let info = SlotInfo {
            uid: u16::try_from(self.slots.len() + 1).unwrap_or(u16::MAX),
            name,
            id: "SubTree".to_string(),
            path: path.clone(),
            kind: NodeKind::SubTree,
            parent,
            ports: Vec::new(),
            subtree_id: Some(id.to_string()),
            attributes,
        };
        let me = self.push_slot(slot, info);
        self.ancestors.push(id.to_string());
        let child_prefix = format!("{path}/");
        if let Some(root) = tree.element.children.first() {
            self.walk(root, new_scope, &child_prefix, Some(me));
        }
        self.ancestors.pop();
        Some(me)
    }
}

/// The child lists of all nodes, from their parent links (nodes are in depth-first order, so
/// each node's children come in order): one vector for the whole tree, each slot's
/// `first_child`/`child_count` pointing into it.
fn link_children(info: &[SlotInfo], slots: &mut [Slot]) -> Vec<u32> {
    for p in info.iter().filter_map(|s| s.parent) {
        slots[p].child_count += 1;
    }
    let mut next = 0u32;
    for s in slots.iter_mut() {
        s.first_child = next;
        next += s.child_count;
    }
    let mut children = vec![0u32; next as usize];
    let mut fill: Vec<u32> = slots.iter().map(|s| s.first_child).collect();
    for (i, s) in info.iter().enumerate() {
        if let Some(p) = s.parent {
            children[fill[p] as usize] = i as u32;
            fill[p] += 1;
        }
    }
    children
}

fn run_walk<'a>(
    project: &'a Project,
    models: crate::model::Models<'a>,
    factory: Option<&'a Factory>,
    tree_id: &str,
) -> Walker<'a> {
    let mut w = Walker {
        project,
        models,
        factory,
        store: BlackboardStore::new(),
        slots: Vec::new(),
        info: Vec::new(),
        origins: HashMap::new(),
        diags: Vec::new(),
        ancestors: vec![tree_id.to_string()],
        depth: 0,
        too_big: false,
    };
    if let Some(t) = project.tree(tree_id) {
        if let Some(root) = t.element.children.first() {
            w.walk(root, 0, "", None);
        }
    }
    w
}

/// The blackboard type check of tree `tree_id`.
pub(crate) fn type_check(project: &Project, models: crate::model::Models<'_>, tree_id: &str) -> Vec<Diagnostic> {
    run_walk(project, models, None, tree_id).diags
}

/// Builds tree `tree_id` (or the main tree) of a checked project.
pub(crate) fn instantiate(factory: &Factory, project: &Project, tree_id: Option<&str>) -> Result<Tree, LoadError> {
    let id = match tree_id.map(str::to_string).or_else(|| project.main_tree.clone()) {
        Some(id) => id,
        None if project.trees.len() == 1 => project.trees[0].id.clone(),
        None => {
            let names: Vec<&str> = project.trees.iter().map(|t| t.id.as_str()).collect();
            return Err(LoadError {
                errors: vec![project.error(
                    0,
                    0,
                    format!(
                        "several trees ({}) and no main_tree_to_execute: choose one",
                        names.join(", ")
                    ),
                )],
            });
        }
    };
    if project.tree(&id).is_none() {
        let names: Vec<&str> = project.trees.iter().map(|t| t.id.as_str()).collect();
        let hint = crate::xml::check::closest(&id, names.iter().copied()).map(|c| format!("; did you mean `{c}`?"));
        return Err(LoadError {
            errors: vec![project.error(0, 0, format!("no BehaviorTree `{id}`{}", hint.unwrap_or_default()))],
        });
    }
    let models = factory.models_view();
    // A project from `Factory::load_*` was checked statically already; the walk below is the
    // type check (its errors are the same).
    if !project.checked_roots.contains(&id) && !project.statically_checked {
        let mut errors = crate::xml::check::check_all(project, models, Some(&id), false);
        errors.retain(|d| d.severity == crate::error::Severity::Error);
        if !errors.is_empty() {
            return Err(LoadError { errors });
        }
    }
    let w = run_walk(project, models, Some(factory), &id);
    if !w.diags.is_empty() {
        return Err(LoadError { errors: w.diags });
    }
    if w.slots.len() > usize::from(u16::MAX) - 1 {
        return Err(LoadError {
            errors: vec![project.error(0, 0, "tree has more than 65534 nodes")],
        });
    }
    let mut used: Vec<&str> = w.info.iter().map(|s| s.id.as_str()).collect();
    used.sort_unstable();
    used.dedup();
    let used_models = used.iter().filter_map(|id| models.get(id).cloned()).collect();
    let mut slots = w.slots;
    let children = link_children(&w.info, &mut slots);
    Ok(Tree {
        models: used_models,
        core: Core {
            slots,
            info: w.info,
            children,
            store: w.store,
            clock: Arc::clone(&factory.clock),
            enums: Arc::new(factory.enums.clone()),
            observers: Vec::new(),
            executed: 0,
            root_ticks: 0,
            wake_up: false,
            tick_time: std::time::Duration::ZERO,
            settings: factory.tree_settings,
        },
        main_tree_id: id,
    })
}
