//! The tree XML that heads a `.btlog`: BT.CPP's `WriteTreeToXML(tree, add_metadata=true,
//! add_builtin_models=true)`, built from [`Tree::nodes`].
//!
//! One `<BehaviorTree ID=".." _fullpath="..">` per tree instance, in instantiation order (the main
//! tree first, `_fullpath=""`; then each SubTree instance in depth-first order, `_fullpath` = the
//! SubTree node's path). Every node element carries `_uid`; ordinary nodes are written as
//! `<RegistrationID name=".." _uid=".." ports...>` with their children; SubTree nodes as
//! `<SubTree ID=".." _fullpath=".." _uid=".." remappings.../>` without children (their tree
//! follows as its own `<BehaviorTree>`). Then `<TreeNodesModel>` with the model of every node ID
//! used (from the factory when given, else just the kind). Indented by 4 spaces like tinyxml2.

use std::collections::BTreeMap;
use std::fmt::Write;

use crate::factory::Factory;
use crate::model::NodeModel;
use crate::observer::NodeInfo;
use crate::status::NodeKind;
use crate::tree::Tree;

fn esc(s: &str) -> std::borrow::Cow<'_, str> {
    quick_xml::escape::escape(s)
}

/// Attributes we write ourselves (so a copy in the node's attribute list is skipped).
fn reserved(name: &str) -> bool {
    matches!(name, "ID" | "name" | "_uid" | "_fullpath")
}

fn indent(out: &mut String, level: usize) {
    for _ in 0..level {
        out.push_str("    ");
    }
}

struct Writer<'t> {
    nodes: Vec<NodeInfo<'t>>,
    by_uid: BTreeMap<u16, usize>,
    out: String,
}

impl Writer<'_> {
    fn node(&mut self, i: usize, level: usize) {
        let (is_subtree, children) = {
            let n = &self.nodes[i];
            let is_subtree = n.kind == NodeKind::SubTree;
            indent(&mut self.out, level);
            let _ = write!(self.out, "<{}", esc(n.registration_id));
            if is_subtree {
                let _ = write!(
                    self.out,
                    " ID=\"{}\" _fullpath=\"{}\"",
                    esc(n.subtree_id.unwrap_or(n.name)),
                    esc(n.path)
                );
            } else {
                let _ = write!(self.out, " name=\"{}\"", esc(n.name));
            }
            let _ = write!(self.out, " _uid=\"{}\"", n.uid);
            for (k, v) in n.attributes.iter().filter(|(k, _)| !reserved(k)) {
                let _ = write!(self.out, " {}=\"{}\"", esc(k), esc(v));
            }
            let children: Vec<usize> = if is_subtree {
                Vec::new()
            } else {
                n.children_uids
                    .iter()
                    .filter_map(|u| self.by_uid.get(u).copied())
                    .collect()
            };
            (is_subtree, children)
        };
        if is_subtree || children.is_empty() {
            self.out.push_str("/>\n");
            return;
        }
        self.out.push_str(">\n");
        for c in children {
            self.node(c, level + 1);
        }
        indent(&mut self.out, level);
        let _ = writeln!(self.out, "</{}>", esc(self.nodes[i].registration_id));
    }

    fn behavior_tree(&mut self, id: &str, fullpath: &str, root: Option<usize>) {
        let _ = write!(
            self.out,
            "    <BehaviorTree ID=\"{}\" _fullpath=\"{}\"",
            esc(id),
            esc(fullpath)
        );
        match root {
            Some(r) => {
                self.out.push_str(">\n");
                self.node(r, 2);
                self.out.push_str("    </BehaviorTree>\n");
            }
            None => self.out.push_str("/>\n"),
        }
    }
}

fn model_xml(out: &mut String, m: &NodeModel) {
    let _ = write!(out, "        <{} ID=\"{}\"", m.kind.as_str(), esc(&m.id));
    if m.ports.is_empty() {
        out.push_str("/>\n");
        return;
    }
    out.push_str(">\n");
    for p in &m.ports {
        let _ = write!(out, "            <{} name=\"{}\"", p.direction.xml_tag(), esc(&p.name));
        if !p.type_name.is_empty() {
            let _ = write!(out, " type=\"{}\"", esc(&p.type_name));
        }
        if let Some(d) = &p.default {
            let _ = write!(out, " default=\"{}\"", esc(d));
        }
        if p.description.is_empty() {
            out.push_str("/>\n");
        } else {
            let _ = writeln!(out, ">{}</{}>", esc(&p.description), p.direction.xml_tag());
        }
    }
    let _ = writeln!(out, "        </{}>", m.kind.as_str());
}

/// The tree as BT.CPP's `WriteTreeToXML(tree, true, true)` writes it (see the module docs).
/// `factory`: where the `<TreeNodesModel>` entries come from (ports, types); without it each used
/// ID is listed with its kind only.
pub fn tree_xml(tree: &Tree, factory: Option<&Factory>) -> String {
    let nodes: Vec<NodeInfo<'_>> = tree.nodes().collect();
    let by_uid = nodes.iter().enumerate().map(|(i, n)| (n.uid, i)).collect();
    let mut w = Writer {
        nodes,
        by_uid,
        out: String::from("<root BTCPP_format=\"4\">\n"),
    };
    let root = w.nodes.iter().position(|n| n.parent_uid.is_none());
    w.behavior_tree(tree.main_tree_id(), "", root);
    let subtrees: Vec<(String, String, Option<usize>)> = w
        .nodes
        .iter()
        .filter(|n| n.kind == NodeKind::SubTree)
        .map(|n| {
            let child = n.children_uids.first().and_then(|u| w.by_uid.get(u).copied());
            (n.subtree_id.unwrap_or(n.name).to_owned(), n.path.to_owned(), child)
        })
        .collect();
    for (id, path, child) in subtrees {
        w.behavior_tree(&id, &path, child);
    }
    let mut used: BTreeMap<&str, NodeKind> = BTreeMap::new();
    for n in &w.nodes {
        if n.kind != NodeKind::SubTree {
            used.insert(n.registration_id, n.kind);
        }
    }
    let mut out = std::mem::take(&mut w.out);
    out.push_str("    <TreeNodesModel>\n");
    for (id, kind) in used {
        match factory.and_then(|f| f.model(id)) {
            Some(m) => model_xml(&mut out, m),
            None => {
                let _ = writeln!(out, "        <{} ID=\"{}\"/>", kind.as_str(), esc(id));
            }
        }
    }
    out.push_str("    </TreeNodesModel>\n</root>\n");
    out
}
