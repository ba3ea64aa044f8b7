//! Writes an instantiated tree back as BT.CPP XML (BT.CPP's `WriteTreeToXML`): the one writer
//! behind [`Tree::to_xml`] and [`tree_xml`] (the `.btlog` header, re-exported as
//! `loggers::tree_xml`).
//!
//! One `<BehaviorTree ID=".." _fullpath="..">` per tree instance, in instantiation order (the main
//! tree first, `_fullpath=""`; then each SubTree instance in depth-first order, `_fullpath` = the
//! SubTree node's path). SubTree nodes are written without children (their tree follows as its own
//! `<BehaviorTree>`). Then `<TreeNodesModel>` with the model of every node ID used, sorted by ID.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write;

use crate::factory::Factory;
use crate::model::{write_model, NodeModel};
use crate::status::NodeKind;
use crate::tree::{Core, Tree};

fn esc(s: &str) -> std::borrow::Cow<'_, str> {
    quick_xml::escape::escape(s)
}

/// Attributes the writer sets itself (a copy in the node's attribute list is skipped).
fn reserved(name: &str) -> bool {
    matches!(name, "ID" | "name" | "_uid" | "_fullpath")
}

/// The three layouts the writer produces.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Style {
    /// BT.CPP's `WriteTreeToXML(tree, add_metadata=true, add_builtin_models=true)`, what Groot2
    /// and the `.btlog` header expect: `<root BTCPP_format="4">`, 4-space indent (tinyxml2),
    /// `<ID name=".." _uid=".." attrs...>`, `<SubTree ID=".." _fullpath=".." _uid=".." attrs.../>`.
    Btcpp,
    /// [`Tree::to_xml`]: an XML declaration and `main_tree_to_execute`, 2-space indent, every node
    /// with `name` (SubTrees too) and its attributes; with `metadata`, then `_uid` and `_fullpath`
    /// on every node and `_fullpath` on every `<BehaviorTree>`. Without `metadata` each tree ID is
    /// written once so the document loads again.
    Export { metadata: bool },
}

impl Style {
    fn indent(self) -> &'static str {
        match self {
            Style::Btcpp => "    ",
            Style::Export { .. } => "  ",
        }
    }
}

struct Writer<'t> {
    core: &'t Core,
    style: Style,
    out: String,
}

impl Writer<'_> {
    fn pad(&mut self, level: usize) {
        for _ in 0..level {
            self.out.push_str(self.style.indent());
        }
    }

    fn node(&mut self, i: usize, level: usize) {
        let core = self.core;
        let s = &core.info[i];
        let children = core.children_of(i);
        let is_subtree = s.kind == NodeKind::SubTree;
        self.pad(level);
        let _ = write!(self.out, "<{}", esc(&s.id));
        let subtree_id = s.subtree_id.as_deref().unwrap_or(&s.name);
        match (self.style, is_subtree) {
            (Style::Btcpp, true) => {
                let _ = write!(
                    self.out,
                    " ID=\"{}\" _fullpath=\"{}\" _uid=\"{}\"",
                    esc(subtree_id),
                    esc(&s.path),
                    s.uid
                );
            }
            (Style::Btcpp, false) => {
                let _ = write!(self.out, " name=\"{}\" _uid=\"{}\"", esc(&s.name), s.uid);
            }
            (Style::Export { .. }, true) => {
                let _ = write!(self.out, " ID=\"{}\" name=\"{}\"", esc(subtree_id), esc(&s.name));
            }
            (Style::Export { .. }, false) => {
                let _ = write!(self.out, " name=\"{}\"", esc(&s.name));
            }
        }
        for (k, v) in s.attributes.iter().filter(|(k, _)| !reserved(k)) {
            let _ = write!(self.out, " {}=\"{}\"", esc(k), esc(v));
        }
        if self.style == (Style::Export { metadata: true }) {
            let _ = write!(self.out, " _uid=\"{}\" _fullpath=\"{}\"", s.uid, esc(&s.path));
        }
        if is_subtree || children.is_empty() {
            self.out.push_str("/>\n");
            return;
        }
        self.out.push_str(">\n");
        for &c in children {
            self.node(c as usize, level + 1);
        }
        self.pad(level);
        let _ = writeln!(self.out, "</{}>", esc(&s.id));
    }

    fn behavior_tree(&mut self, id: &str, fullpath: &str, root: Option<usize>) {
        self.pad(1);
        let _ = write!(self.out, "<BehaviorTree ID=\"{}\"", esc(id));
        if self.style != (Style::Export { metadata: false }) {
            let _ = write!(self.out, " _fullpath=\"{}\"", esc(fullpath));
        }
        match root {
            Some(r) => {
                self.out.push_str(">\n");
                self.node(r, 2);
                self.pad(1);
                self.out.push_str("</BehaviorTree>\n");
            }
            None => self.out.push_str("/>\n"),
        }
    }
}

/// The whole document in `style`; `model_of` gives the `<TreeNodesModel>` entry of a used ID
/// (`None`: the ID is listed with its kind only).
fn write_tree<'m>(tree: &Tree, style: Style, model_of: &dyn Fn(&str) -> Option<&'m NodeModel>) -> String {
    let slots = &tree.core.info;
    let mut w = Writer {
        core: &tree.core,
        style,
        out: String::new(),
    };
    match style {
        Style::Btcpp => w.out.push_str("<root BTCPP_format=\"4\">\n"),
        Style::Export { .. } => {
            let _ = write!(
                w.out,
                "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root BTCPP_format=\"4\" main_tree_to_execute=\"{}\">\n",
                esc(&tree.main_tree_id)
            );
        }
    }
    // Slots are in depth-first order, the main tree's root first.
    w.behavior_tree(&tree.main_tree_id, "", slots.iter().position(|s| s.parent.is_none()));
    let mut written = BTreeSet::new();
    for (i, s) in slots.iter().enumerate().filter(|(_, s)| s.kind == NodeKind::SubTree) {
        let id = s.subtree_id.as_deref().unwrap_or(&s.name);
        if style == (Style::Export { metadata: false }) && !written.insert(id) {
            continue; // one definition per ID, or the export would not load again
        }
        let root = tree.core.children_of(i).first().map(|&c| c as usize);
        w.behavior_tree(id, &s.path, root);
    }
    let used: BTreeMap<&str, NodeKind> = slots
        .iter()
        .filter(|s| s.kind != NodeKind::SubTree)
        .map(|s| (s.id.as_str(), s.kind))
        .collect();
    let indent = style.indent();
    let mut out = w.out;
    let _ = writeln!(out, "{indent}<TreeNodesModel>");
    for (id, kind) in used {
        match model_of(id) {
            Some(m) => write_model(&mut out, m, indent, 2),
            None => {
                let _ = writeln!(out, "{indent}{indent}<{} ID=\"{}\"/>", kind.as_str(), esc(id));
            }
        }
    }
    let _ = writeln!(out, "{indent}</TreeNodesModel>\n</root>");
    out
}

/// The tree as BT.CPP's `WriteTreeToXML(tree, true, true)` writes it: the `.btlog` header that
/// Groot2 replays (see the module docs). `factory`: where the `<TreeNodesModel>` entries come from
/// (ports, types); without it each used ID is listed with its kind only.
pub fn tree_xml(tree: &Tree, factory: Option<&Factory>) -> String {
    write_tree(tree, Style::Btcpp, &|id| factory.and_then(|f| f.model(id)))
}

impl Tree {
    /// The tree as XML with the models of the IDs it uses, kept from the factory that built it.
    /// `metadata` adds `_uid`/`_fullpath` attributes to every node (after its own attributes);
    /// without it each `<BehaviorTree>` ID is written once and the document loads again.
    /// For the exact `.btlog` header layout use [`tree_xml`].
    pub fn to_xml(&self, metadata: bool) -> String {
        write_tree(self, Style::Export { metadata }, &|id| {
            self.models.iter().find(|m| m.id == id)
        })
    }
}
