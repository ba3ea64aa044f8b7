//! The complete static check of a loaded [`Project`] against node models: every problem is
//! reported with its position (unknown IDs with the closest known name, ports, children counts,
//! literals, scripts, missing or recursive SubTrees), then the blackboard type check.

use crate::error::Diagnostic;
use crate::ports::{blackboard_key, PortDirection};
use crate::tree::{POST_NAMES, PRE_NAMES};
use crate::xml::dom::{Attr, Element};
use crate::xml::loader::Project;

/// Tags of the explicit form.
pub(crate) const EXPLICIT_TAGS: [&str; 5] = ["Action", "Condition", "Control", "Decorator", "SubTree"];

/// Attributes that are never ports.
pub(crate) fn is_reserved_attribute(name: &str) -> bool {
    name == "name" || name == "ID" || PRE_NAMES.contains(&name) || POST_NAMES.contains(&name)
}

/// BT.CPP's `IsAllowedPortName`: starts with a letter, no reserved name.
pub(crate) fn is_port_name(name: &str) -> bool {
    name.chars().next().is_some_and(|c| c.is_ascii_alphabetic()) && !is_reserved_attribute(name)
}

/// The closest of `candidates` to `name`, if close enough to be a plausible typo.
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let lower = name.to_lowercase();
    let mut best: Option<(f64, &str)> = None;
    for c in candidates {
        let score = strsim::jaro_winkler(&lower, &c.to_lowercase());
        if best.is_none_or(|(b, _)| score > b) {
            best = Some((score, c));
        }
    }
    best.filter(|(s, _)| *s >= 0.75).map(|(_, c)| c)
}

fn suggestion(name: &str, candidates: &[&str]) -> String {
    match closest(name, candidates.iter().copied()) {
        Some(c) => format!("; did you mean `{c}`?"),
        None => String::new(),
    }
}

/// Checks one script attribute; reports at the exact column inside the attribute when possible.
///
/// `what` names the attribute in the error (built only when there is one).
pub(crate) fn check_script(
    project: &Project,
    file: usize,
    attr: &Attr,
    what: impl FnOnce() -> String,
    buffers: &mut crate::script::ParseBuffers,
    out: &mut Vec<Diagnostic>,
) {
    if let Err(e) = crate::script::validate_with(&attr.value, buffers) {
        let loc = e.location();
        let offset = if attr.value_is_verbatim && !loc.is_unknown() && loc.offset <= attr.value.len() {
            attr.value_offset + loc.offset
        } else {
            attr.offset
        };
        out.push(project.error(file, offset, format!("bad script in {}: {}", what(), e.message())));
    }
}

/// Resolves the registration ID of an element (compact or explicit form).
pub(crate) fn element_id(el: &Element) -> Option<&str> {
    if EXPLICIT_TAGS.contains(&el.name.as_str()) {
        el.attr("ID")
    } else {
        Some(el.name.as_str())
    }
}

struct Checker<'a> {
    project: &'a Project,
    models: crate::model::Models<'a>,
    tree_names: Vec<&'a str>,
    /// Reused by every script check.
    buffers: crate::script::ParseBuffers,
    out: Vec<Diagnostic>,
}

impl Checker<'_> {
    fn err(&mut self, file: usize, offset: usize, msg: String) {
        let d = self.project.error(file, offset, msg);
        self.out.push(d);
    }

    fn check_conditions(&mut self, el: &Element) {
        for a in &el.attrs {
            if PRE_NAMES.contains(&a.name.as_str()) || POST_NAMES.contains(&a.name.as_str()) {
                let what = || format!("`{}`", a.name);
                check_script(self.project, el.file, a, what, &mut self.buffers, &mut self.out);
            }
        }
    }

    fn element(&mut self, el: &Element) {
        let explicit = EXPLICIT_TAGS.contains(&el.name.as_str());
        let id = if explicit {
            match el.attr("ID") {
                Some(id) => id,
                None => {
                    self.err(el.file, el.offset, format!("<{}> needs an ID attribute", el.name));
                    return;
                }
            }
        } else {
            if let Some(a) = el.attr_full("ID") {
                self.err(
                    el.file,
                    a.offset,
                    format!("attribute ID is not allowed in <{}> (compact form)", el.name),
                );
            }
            el.name.as_str()
        };
        self.check_conditions(el);
        if el.name == "SubTree" {
            self.subtree(el, id);
            return;
        }
        let Some(model) = self.models.get(id) else {
            // Only on an error: the catalogue's names, for the suggestion.
            let mut cands = self.models.names();
            cands.extend(self.tree_names.iter().copied());
            let hint = if self.tree_names.contains(&id) {
                format!("; `{id}` is a BehaviorTree: use <SubTree ID=\"{id}\"/>")
            } else {
                suggestion(id, &cands)
            };
            self.err(el.file, el.offset, format!("unknown node `{id}`{hint}"));
            for c in &el.children {
                self.element(c);
            }
            return;
        };
        let n = el.children.len();
        let ok = n >= model.min_children && model.max_children.is_none_or(|m| n <= m);
        if !ok {
            let want = match (model.min_children, model.max_children) {
                (a, Some(b)) if a == b && a == 0 => "no children".to_string(),
                (a, Some(b)) if a == b => format!("exactly {a} child{}", if a == 1 { "" } else { "ren" }),
                (a, Some(b)) => format!("{a} to {b} children"),
                (a, None) => format!("at least {a} child{}", if a == 1 { "" } else { "ren" }),
            };
            self.err(
                el.file,
                el.offset,
                format!("`{id}` ({}) takes {want}, found {n}", model.kind),
            );
        }
        for a in &el.attrs {
            if is_reserved_attribute(&a.name) || !is_port_name(&a.name) {
                continue;
            }
            let Some(port) = model.port(&a.name) else {
                let port_names: Vec<&str> = model.ports.iter().map(|p| p.name.as_str()).collect();
                let known = if port_names.is_empty() {
                    "it has no ports".to_string()
                } else {
                    format!("known ports: {}", port_names.join(", "))
                };
                let hint = suggestion(&a.name, &port_names);
                self.err(
                    el.file,
                    a.offset,
                    format!("`{id}` has no port `{}`{hint} ({known})", a.name),
                );
                continue;
            };
            if a.value.trim() == "{=}" {
                continue;
            }
            if let Some(key) = blackboard_key(&a.value) {
                if key.is_empty() || key == "@" {
                    self.err(el.file, a.offset, format!("empty blackboard key in port `{}`", a.name));
                }
                continue;
            }
            if port.direction == PortDirection::Output {
                self.err(
                    el.file,
                    a.offset,
                    format!(
                        "output port `{}` of `{id}` must be a blackboard entry `{{key}}`, not `{}`",
                        a.name, a.value
                    ),
                );
                continue;
            }
            if port.script {
                let what = || format!("port `{}` of `{id}`", a.name);
                check_script(self.project, el.file, a, what, &mut self.buffers, &mut self.out);
            } else if let Some(parse) = port.parse {
                if let Err(msg) = parse(&a.value) {
                    self.err(
                        el.file,
                        a.value_offset,
                        format!(
                            "bad value `{}` for port `{}` of `{id}` (type {}): {msg}",
                            a.value, a.name, port.type_name
                        ),
                    );
                }
            }
        }
        for p in &model.ports {
            if p.required && p.default.is_none() && el.attr(&p.name).is_none() {
                self.err(
                    el.file,
                    el.offset,
                    format!("`{id}` is missing its required port `{}`", p.name),
                );
            }
        }
        for c in &el.children {
            self.element(c);
        }
    }

    fn subtree(&mut self, el: &Element, id: &str) {
        if self.project.tree(id).is_none() {
            let hint = suggestion(id, &self.tree_names);
            self.err(el.file, el.offset, format!("SubTree `{id}` does not exist{hint}"));
        }
        if !el.children.is_empty() {
            self.err(
                el.file,
                el.offset,
                format!("<SubTree ID=\"{id}\"> must not have children"),
            );
        }
        let mut autoremap = false;
        for a in &el.attrs {
            if a.name == "_autoremap" {
                match crate::value::PortValue::from_port_str(&a.value) {
                    Ok(b) => autoremap = b,
                    Err(msg) => {
                        let m: String = msg;
                        self.err(el.file, a.value_offset, format!("bad value for `_autoremap`: {m}"));
                    }
                }
            }
        }
        if let Some(model) = self.project.subtree_model(id) {
            for p in &model.ports {
                if el.attr(&p.name).is_none() && !autoremap && p.default.is_none() {
                    self.err(
                        el.file,
                        el.offset,
                        format!(
                            "SubTree `{id}` is missing its port `{}` (declared in <TreeNodesModel> without a default)",
                            p.name
                        ),
                    );
                }
            }
        }
    }
}

fn subtree_refs(el: &Element, out: &mut Vec<(String, usize, usize)>) {
    if el.name == "SubTree" {
        if let Some(id) = el.attr("ID") {
            out.push((id.to_string(), el.file, el.offset));
        }
    }
    for c in &el.children {
        subtree_refs(c, out);
    }
}

fn check_recursion(project: &Project, out: &mut Vec<Diagnostic>) {
    let ids: Vec<&str> = project.trees.iter().map(|t| t.id.as_str()).collect();
    let index = |id: &str| ids.iter().position(|t| *t == id);
    let edges: Vec<Vec<(usize, usize, usize)>> = project
        .trees
        .iter()
        .map(|t| {
            let mut r = Vec::new();
            subtree_refs(&t.element, &mut r);
            r.into_iter()
                .filter_map(|(id, file, offset)| index(&id).map(|j| (j, file, offset)))
                .collect()
        })
        .collect();
    // Iterative three-colour DFS: linear in trees + references, reports each back edge once.
    let mut colour = vec![0u8; ids.len()]; // 0 new, 1 on the path, 2 done
    for start in 0..ids.len() {
        if colour[start] != 0 {
            continue;
        }
        let mut path: Vec<(usize, usize)> = vec![(start, 0)];
        colour[start] = 1;
        while let Some(top) = path.last_mut() {
            let (node, next) = (top.0, top.1);
            if next >= edges[node].len() {
                colour[node] = 2;
                path.pop();
                continue;
            }
            top.1 += 1;
            let (target, file, offset) = edges[node][next];
            match colour[target] {
                0 => {
                    colour[target] = 1;
                    path.push((target, 0));
                }
                1 => {
                    let pos = path.iter().position(|(n, _)| *n == target).unwrap_or(0);
                    let mut chain: Vec<&str> = path[pos..].iter().map(|(n, _)| ids[*n]).collect();
                    chain.push(ids[target]);
                    out.push(project.error(
                        file,
                        offset,
                        format!("SubTree `{}` includes itself ({})", ids[target], chain.join(" -> ")),
                    ));
                }
                _ => {}
            }
        }
    }
}

/// Runs every static check plus, when `type_check`, the blackboard type check (only when the
/// static checks passed; instantiation does the same walk and reports the same errors). `tree_id`: the tree to type-check (default: main tree, or every root tree).
pub(crate) fn check_all(
    project: &Project,
    models: crate::model::Models<'_>,
    tree_id: Option<&str>,
    type_check: bool,
) -> Vec<Diagnostic> {
    let mut c = Checker {
        project,
        models,
        tree_names: project.trees.iter().map(|t| t.id.as_str()).collect(),
        buffers: crate::script::ParseBuffers::default(),
        out: Vec::new(),
    };
    for t in &project.trees {
        let el = &t.element;
        if el.children.len() != 1 {
            c.err(
                el.file,
                el.offset,
                format!(
                    "<BehaviorTree ID=\"{}\"> must have exactly 1 child, found {}",
                    t.id,
                    el.children.len()
                ),
            );
        }
        if models.contains_key(&t.id) {
            c.err(
                el.file,
                el.offset,
                format!("BehaviorTree ID `{}` is the name of a registered node", t.id),
            );
        }
        for ch in &el.children {
            c.element(ch);
        }
    }
    if let Some(m) = &project.main_tree {
        if project.tree(m).is_none() && !project.trees.is_empty() {
            let names: Vec<&str> = project.trees.iter().map(|t| t.id.as_str()).collect();
            let hint = suggestion(m, &names);
            let d = Diagnostic {
                file: project.files.first().map_or_else(String::new, |f| f.display.clone()),
                line: 1,
                column: 1,
                message: format!("main_tree_to_execute `{m}` is not a BehaviorTree of this file{hint}"),
                severity: crate::error::Severity::Error,
            };
            c.out.push(d);
        }
    }
    let mut out = c.out;
    check_recursion(project, &mut out);
    if out.is_empty() && type_check {
        for root in crate::xml::build::roots_to_check(project, tree_id) {
            out.extend(crate::xml::build::type_check(project, models, &root));
        }
    }
    out.sort_by(|a, b| (&a.file, a.line, a.column).cmp(&(&b.file, b.line, b.column)));
    out.dedup();
    out
}
