//! Node models (BT.CPP's manifests): ID, kind, ports and child-count rules. Built from a node's
//! static [`PortSpec`] list or read from a `<TreeNodesModel>`; exported back as that XML.

use crate::ports::{parser_for_type_name, ParseFn, PortDirection, PortSpec};
use crate::status::NodeKind;
use crate::xml::dom::Element;

/// One port of a [`NodeModel`].
#[derive(Debug, Clone)]
pub struct PortModel {
    /// Name.
    pub name: String,
    /// Direction.
    pub direction: PortDirection,
    /// Type name (empty: untyped).
    pub type_name: String,
    /// Default value (literal or `{key}`).
    pub default: Option<String>,
    /// Description.
    pub description: String,
    /// Must be set in the XML.
    pub required: bool,
    /// The value is a script (checked at load).
    pub script: bool,
    /// Literal parser, when the type is known.
    pub parse: Option<ParseFn>,
}

impl PortModel {
    /// From a static spec.
    pub fn from_spec(s: &PortSpec) -> Self {
        PortModel {
            name: s.name.to_string(),
            direction: s.direction,
            type_name: s.ty.name.to_string(),
            default: s.default.map(str::to_string),
            description: s.description.to_string(),
            required: s.required && s.default.is_none(),
            script: false,
            parse: s.ty.parse,
        }
    }
}

/// What the loader knows about a node ID.
#[derive(Debug, Clone)]
pub struct NodeModel {
    /// Registration ID.
    pub id: String,
    /// Category.
    pub kind: NodeKind,
    /// Ports.
    pub ports: Vec<PortModel>,
    /// Fewest children.
    pub min_children: usize,
    /// Most children (`None`: unbounded).
    pub max_children: Option<usize>,
    /// Part of the built-in catalogue (omitted from exports that exclude built-ins).
    pub builtin: bool,
}

impl NodeModel {
    /// A model with the default child rule of `kind`.
    pub fn new(id: &str, kind: NodeKind, ports: Vec<PortModel>) -> Self {
        let (min_children, max_children) = match kind {
            NodeKind::Action | NodeKind::Condition | NodeKind::SubTree => (0, Some(0)),
            NodeKind::Control => (1, None),
            NodeKind::Decorator => (1, Some(1)),
        };
        NodeModel {
            id: id.to_string(),
            kind,
            ports,
            min_children,
            max_children,
            builtin: false,
        }
    }

    /// From static specs.
    pub fn from_specs(id: &str, kind: NodeKind, specs: &[PortSpec]) -> Self {
        Self::new(id, kind, specs.iter().map(PortModel::from_spec).collect())
    }

    /// Sets the child-count rule.
    pub fn with_children(mut self, min: usize, max: Option<usize>) -> Self {
        self.min_children = min;
        self.max_children = max;
        self
    }

    /// Marks ports whose value is a script.
    pub fn with_script_ports(mut self, names: &[&str]) -> Self {
        for p in &mut self.ports {
            if names.contains(&p.name.as_str()) {
                p.script = true;
            }
        }
        self
    }

    /// The port `name`.
    pub fn port(&self, name: &str) -> Option<&PortModel> {
        self.ports.iter().find(|p| p.name == name)
    }

    /// Reads one entry of a `<TreeNodesModel>` (`<Action ID="X"><input_port .../></Action>`).
    pub fn from_element(el: &Element) -> Result<Self, String> {
        let kind = NodeKind::parse(&el.name).ok_or_else(|| format!("unknown model tag <{}>", el.name))?;
        let id = el
            .attr("ID")
            .ok_or_else(|| format!("<{}> in <TreeNodesModel> has no ID", el.name))?;
        let mut ports = Vec::new();
        for p in &el.children {
            let Some(direction) = PortDirection::from_xml_tag(&p.name) else {
                if p.name == "MetadataFields" || p.name == "metadata" {
                    continue;
                }
                return Err(format!("unknown tag <{}> in the model of `{id}`", p.name));
            };
            let name = p.attr("name").ok_or_else(|| format!("a port of `{id}` has no name"))?;
            let type_name = p.attr("type").unwrap_or("").to_string();
            ports.push(PortModel {
                name: name.to_string(),
                direction,
                parse: parser_for_type_name(&type_name),
                type_name,
                default: p.attr("default").map(str::to_string),
                description: p.text.clone(),
                required: p.attr("required") == Some("true"),
                script: false,
            });
        }
        let mut m = NodeModel::new(id, kind, ports);
        if kind == NodeKind::Control {
            if let Some(n) = el.attr("children").and_then(|s| s.parse::<usize>().ok()) {
                m = m.with_children(n, Some(n));
            }
        }
        Ok(m)
    }
}

/// The node models a load is checked and built against: a factory's registrations plus (for
/// `check_files`) models read from `<TreeNodesModel>` files, which never shadow a registration.
/// Borrowed, so loading never copies the catalogue.
#[derive(Clone, Copy)]
pub(crate) struct Models<'a> {
    pub(crate) regs: &'a std::collections::BTreeMap<String, crate::factory::Registration>,
    pub(crate) extra: Option<&'a std::collections::BTreeMap<String, NodeModel>>,
}

impl<'a> Models<'a> {
    /// The model of `id`.
    pub(crate) fn get(&self, id: &str) -> Option<&'a NodeModel> {
        self.regs
            .get(id)
            .map(|r| &r.model)
            .or_else(|| self.extra.and_then(|e| e.get(id)))
    }
    /// Whether `id` is known.
    pub(crate) fn contains_key(&self, id: &str) -> bool {
        self.get(id).is_some()
    }
    /// Every known ID (for suggestions).
    pub(crate) fn names(&self) -> Vec<&'a str> {
        let mut v: Vec<&str> = self.regs.keys().map(String::as_str).collect();
        if let Some(e) = self.extra {
            v.extend(e.keys().map(String::as_str).filter(|k| !self.regs.contains_key(*k)));
        }
        v
    }
}

fn escape(s: &str) -> std::borrow::Cow<'_, str> {
    quick_xml::escape::escape(s)
}

fn pad(out: &mut String, indent: &str, level: usize) {
    for _ in 0..level {
        out.push_str(indent);
    }
}

/// Writes one `<TreeNodesModel>` entry (`<Action ID="X">` with its ports) at `level` steps of
/// `indent`; the one writer behind [`tree_nodes_model_xml`] and the tree exports.
pub(crate) fn write_model(out: &mut String, m: &NodeModel, indent: &str, level: usize) {
    use std::fmt::Write;
    pad(out, indent, level);
    let _ = write!(out, "<{} ID=\"{}\"", m.kind.as_str(), escape(&m.id));
    if m.ports.is_empty() {
        out.push_str("/>\n");
        return;
    }
    out.push_str(">\n");
    for p in &m.ports {
        pad(out, indent, level + 1);
        let _ = write!(out, "<{} name=\"{}\"", p.direction.xml_tag(), escape(&p.name));
        if !p.type_name.is_empty() {
            let _ = write!(out, " type=\"{}\"", escape(&p.type_name));
        }
        if let Some(d) = &p.default {
            let _ = write!(out, " default=\"{}\"", escape(d));
        }
        if p.description.is_empty() {
            out.push_str("/>\n");
        } else {
            let _ = writeln!(out, ">{}</{}>", escape(&p.description), p.direction.xml_tag());
        }
    }
    pad(out, indent, level);
    let _ = writeln!(out, "</{}>", m.kind.as_str());
}

/// Writes `<root BTCPP_format="4"><TreeNodesModel>...` for `models` (BT.CPP's
/// `writeTreeNodesModelXML`).
pub fn tree_nodes_model_xml<'a>(models: impl IntoIterator<Item = &'a NodeModel>) -> String {
    let mut out =
        String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root BTCPP_format=\"4\">\n  <TreeNodesModel>\n");
    for m in models {
        write_model(&mut out, m, "  ", 2);
    }
    out.push_str("  </TreeNodesModel>\n</root>\n");
    out
}
