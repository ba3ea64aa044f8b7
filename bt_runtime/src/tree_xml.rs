//! Writes an instantiated tree back as BT.CPP XML (BT.CPP's `WriteTreeToXML`): every SubTree
//! instance becomes its own `<BehaviorTree>`, nodes carry `_uid` and `_fullpath` when asked (what
//! Groot2 and the `.btlog` header expect), followed by the `<TreeNodesModel>` of the IDs used.

use std::fmt::Write;

use crate::model::tree_nodes_model_xml;
use crate::status::NodeKind;
use crate::tree::Tree;

fn esc(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}

impl Tree {
    /// The tree as XML; `metadata` adds `_uid`/`_fullpath` attributes.
    pub fn to_xml(&self, metadata: bool) -> String {
        let slots = &self.core.slots;
        let mut out = format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root BTCPP_format=\"4\" main_tree_to_execute=\"{}\">\n",
            esc(&self.main_tree_id)
        );
        // (tree id, SubTree slot or None for the main tree, root slot)
        let mut queue: Vec<(String, Option<usize>, Option<usize>)> =
            vec![(self.main_tree_id.clone(), None, slots.first().map(|_| 0))];
        let mut qi = 0;
        while qi < queue.len() {
            let (id, sub, root) = queue[qi].clone();
            qi += 1;
            let full = sub.map_or(String::new(), |s| slots[s].path.clone());
            if metadata {
                let _ = writeln!(out, "  <BehaviorTree ID=\"{}\" _fullpath=\"{}\">", esc(&id), esc(&full));
            } else {
                let _ = writeln!(out, "  <BehaviorTree ID=\"{}\">", esc(&id));
            }
            // Iterative depth-first walk: (slot, depth, closing?)
            let mut stack: Vec<(usize, usize, bool)> = root.map(|r| vec![(r, 2, false)]).unwrap_or_default();
            while let Some((i, depth, closing)) = stack.pop() {
                let s = &slots[i];
                let pad = "  ".repeat(depth);
                if closing {
                    let _ = writeln!(out, "{pad}</{}>", esc(&s.id));
                    continue;
                }
                let tag = if s.kind == NodeKind::SubTree {
                    "SubTree"
                } else {
                    s.id.as_str()
                };
                let _ = write!(out, "{pad}<{tag}");
                if s.kind == NodeKind::SubTree {
                    let sid = s.subtree_id.clone().unwrap_or_default();
                    let _ = write!(out, " ID=\"{}\"", esc(&sid));
                    queue.push((sid, Some(i), s.children.first().copied()));
                }
                let _ = write!(out, " name=\"{}\"", esc(&s.name));
                for (k, v) in &s.attributes {
                    if k != "name" {
                        let _ = write!(out, " {}=\"{}\"", esc(k), esc(v));
                    }
                }
                if metadata {
                    let _ = write!(out, " _uid=\"{}\" _fullpath=\"{}\"", s.uid, esc(&s.path));
                }
                if s.kind == NodeKind::SubTree || s.children.is_empty() {
                    out.push_str("/>\n");
                } else {
                    out.push_str(">\n");
                    stack.push((i, depth, true));
                    for &c in s.children.iter().rev() {
                        stack.push((c, depth + 1, false));
                    }
                }
            }
            out.push_str("  </BehaviorTree>\n");
        }
        let models = tree_nodes_model_xml(self.models.iter());
        // Splice the <TreeNodesModel> element of the model document into this one.
        if let (Some(a), Some(b)) = (models.find("  <TreeNodesModel>"), models.rfind("</root>")) {
            out.push_str(&models[a..b]);
        }
        out.push_str("</root>\n");
        out
    }
}
