//! Port declarations: a node's ports are a static list of [`PortSpec`] (name, direction, type,
//! default, description), used both by the loader's checks and by the `<TreeNodesModel>` export.

use crate::value::{parse_as, PortValue, Value};

/// Direction of a port (BT.CPP's `PortDirection`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PortDirection {
    /// Read by the node.
    Input,
    /// Written by the node.
    Output,
    /// Read and written (BT.CPP's `BidirectionalPort`).
    InOut,
}

impl PortDirection {
    /// Tag used in `<TreeNodesModel>`: `input_port`, `output_port`, `inout_port`.
    pub fn xml_tag(self) -> &'static str {
        match self {
            PortDirection::Input => "input_port",
            PortDirection::Output => "output_port",
            PortDirection::InOut => "inout_port",
        }
    }
    /// Inverse of [`PortDirection::xml_tag`]; also reads `bidirectional_port`, the tag Nav2's
    /// `nav2_tree_nodes.xml` (main) and Groot2 use for an InOut port.
    pub fn from_xml_tag(tag: &str) -> Option<Self> {
        Some(match tag {
            "input_port" => PortDirection::Input,
            "output_port" => PortDirection::Output,
            "inout_port" | "bidirectional_port" => PortDirection::InOut,
            _ => return None,
        })
    }
    /// Input or InOut.
    pub fn reads(self) -> bool {
        !matches!(self, PortDirection::Output)
    }
    /// Output or InOut.
    pub fn writes(self) -> bool {
        !matches!(self, PortDirection::Input)
    }
}

/// Parser of a port literal into a stored value.
pub type ParseFn = fn(&str) -> Result<Value, String>;

/// The type of a port: its name (for type checks and the model) and its literal parser.
#[derive(Debug, Clone, Copy)]
pub struct PortType {
    /// BT.CPP-style type name; empty for an untyped port.
    pub name: &'static str,
    /// Literal parser; `None` for an untyped port (literals stay strings).
    pub parse: Option<ParseFn>,
}

impl PortType {
    /// The type `T`.
    pub const fn of<T: PortValue>() -> Self {
        PortType {
            name: T::TYPE_NAME,
            parse: Some(parse_as::<T>),
        }
    }
    /// An untyped port (any value; BT.CPP's `AnyTypeAllowed`).
    pub const ANY: PortType = PortType { name: "", parse: None };
}

/// Whether a type name takes part in blackboard type checks (BT.CPP's `isStronglyTyped`).
pub fn is_strongly_typed(type_name: &str) -> bool {
    !type_name.is_empty() && type_name != "BT::Any" && type_name != "BT::AnyTypeAllowed"
}

/// Parser for a type named in a `<TreeNodesModel>` file, when it is one we know.
pub fn parser_for_type_name(name: &str) -> Option<ParseFn> {
    Some(match name {
        "bool" => parse_as::<bool>,
        "int" => parse_as::<i32>,
        "unsigned int" | "unsigned" => parse_as::<u32>,
        "long" | "int64_t" | "long int" => parse_as::<i64>,
        "unsigned long" | "uint64_t" | "size_t" => parse_as::<u64>,
        "double" => parse_as::<f64>,
        "float" => parse_as::<f32>,
        "std::string" | "string" => parse_as::<String>,
        "BT::NodeStatus" => parse_as::<crate::NodeStatus>,
        _ => return None,
    })
}

/// One declared port.
#[derive(Debug, Clone, Copy)]
pub struct PortSpec {
    /// Attribute name in the XML.
    pub name: &'static str,
    /// Input, output or both.
    pub direction: PortDirection,
    /// Type name and literal parser.
    pub ty: PortType,
    /// Default used when the XML does not set the port (a literal or `{key}`).
    pub default: Option<&'static str>,
    /// One-line description (exported to the model).
    pub description: &'static str,
    /// The loader reports a missing attribute as an error (only meaningful without a default).
    pub required: bool,
}

impl PortSpec {
    /// A port of type `T`.
    pub const fn new<T: PortValue>(direction: PortDirection, name: &'static str) -> Self {
        PortSpec {
            name,
            direction,
            ty: PortType::of::<T>(),
            default: None,
            description: "",
            required: false,
        }
    }
    /// An untyped port.
    pub const fn untyped(direction: PortDirection, name: &'static str) -> Self {
        PortSpec {
            name,
            direction,
            ty: PortType::ANY,
            default: None,
            description: "",
            required: false,
        }
    }
    /// An untyped port (no blackboard type check, like BT.CPP's `AnyTypeAllowed`) whose literals
    /// are still parsed, and checked at load, as `T` (the loops' `queue`).
    pub const fn untyped_with_literals<T: PortValue>(direction: PortDirection, name: &'static str) -> Self {
        PortSpec {
            name,
            direction,
            ty: PortType {
                name: "",
                parse: Some(parse_as::<T>),
            },
            default: None,
            description: "",
            required: false,
        }
    }
    /// Sets the default.
    pub const fn default_value(mut self, default: &'static str) -> Self {
        self.default = Some(default);
        self
    }
    /// Sets the description.
    pub const fn describe(mut self, description: &'static str) -> Self {
        self.description = description;
        self
    }
    /// Marks the port as required in the XML.
    pub const fn required(mut self) -> Self {
        self.required = true;
        self
    }
}

/// An input port of type `T`.
pub const fn input_port<T: PortValue>(name: &'static str) -> PortSpec {
    PortSpec::new::<T>(PortDirection::Input, name)
}
/// An output port of type `T`.
pub const fn output_port<T: PortValue>(name: &'static str) -> PortSpec {
    PortSpec::new::<T>(PortDirection::Output, name)
}
/// An input/output port of type `T`.
pub const fn inout_port<T: PortValue>(name: &'static str) -> PortSpec {
    PortSpec::new::<T>(PortDirection::InOut, name)
}

/// If `value` is a blackboard reference `{key}` returns `key` (`{=}` is handled by the loader).
pub fn blackboard_key(value: &str) -> Option<&str> {
    let v = value.trim();
    if v.len() >= 3 && v.starts_with('{') && v.ends_with('}') {
        Some(v[1..v.len() - 1].trim())
    } else {
        None
    }
}
