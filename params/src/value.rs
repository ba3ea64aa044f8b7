//! Parameter values and types, as `rcl_interfaces/msg/ParameterValue` and `ParameterType` carry
//! them, without any DDS type: `ros_node` converts them to and from the wire.

/// A parameter value (rcl_interfaces/msg/ParameterValue, one variant per `ParameterType`).
#[derive(Debug, Clone, PartialEq, Default)]
pub enum ParamValue {
    /// No value (`PARAMETER_NOT_SET`): an unknown name in a get request.
    #[default]
    NotSet,
    /// `bool`.
    Boolean(bool),
    /// `int64`.
    Integer(i64),
    /// `float64`.
    Double(f64),
    /// `string`.
    String(String),
    /// `byte[]`.
    ByteArray(Vec<u8>),
    /// `bool[]`.
    BooleanArray(Vec<bool>),
    /// `int64[]`.
    IntegerArray(Vec<i64>),
    /// `float64[]`.
    DoubleArray(Vec<f64>),
    /// `string[]`.
    StringArray(Vec<String>),
}

/// A parameter type; the discriminants are rcl_interfaces/msg/ParameterType's constants.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum ParamType {
    /// `PARAMETER_NOT_SET` (0).
    NotSet = 0,
    /// `PARAMETER_BOOL` (1).
    Bool = 1,
    /// `PARAMETER_INTEGER` (2).
    Integer = 2,
    /// `PARAMETER_DOUBLE` (3).
    Double = 3,
    /// `PARAMETER_STRING` (4).
    String = 4,
    /// `PARAMETER_BYTE_ARRAY` (5).
    ByteArray = 5,
    /// `PARAMETER_BOOL_ARRAY` (6).
    BoolArray = 6,
    /// `PARAMETER_INTEGER_ARRAY` (7).
    IntegerArray = 7,
    /// `PARAMETER_DOUBLE_ARRAY` (8).
    DoubleArray = 8,
    /// `PARAMETER_STRING_ARRAY` (9).
    StringArray = 9,
}

impl ParamValue {
    /// The value's type.
    pub fn param_type(&self) -> ParamType {
        match self {
            ParamValue::NotSet => ParamType::NotSet,
            ParamValue::Boolean(_) => ParamType::Bool,
            ParamValue::Integer(_) => ParamType::Integer,
            ParamValue::Double(_) => ParamType::Double,
            ParamValue::String(_) => ParamType::String,
            ParamValue::ByteArray(_) => ParamType::ByteArray,
            ParamValue::BooleanArray(_) => ParamType::BoolArray,
            ParamValue::IntegerArray(_) => ParamType::IntegerArray,
            ParamValue::DoubleArray(_) => ParamType::DoubleArray,
            ParamValue::StringArray(_) => ParamType::StringArray,
        }
    }

    /// Describes the value for error messages (`double 1.5`).
    pub fn describe(&self) -> String {
        match self {
            ParamValue::NotSet => "not set".into(),
            ParamValue::Boolean(b) => format!("bool {b}"),
            ParamValue::Integer(i) => format!("integer {i}"),
            ParamValue::Double(d) => format!("double {d}"),
            ParamValue::String(s) => format!("string {s:?}"),
            ParamValue::ByteArray(a) => format!("byte array of {}", a.len()),
            ParamValue::BooleanArray(a) => format!("bool array {a:?}"),
            ParamValue::IntegerArray(a) => format!("integer array {a:?}"),
            ParamValue::DoubleArray(a) => format!("double array {a:?}"),
            ParamValue::StringArray(a) => format!("string array {a:?}"),
        }
    }

    /// True for an array of length zero (of any element type: YAML `[]` has no element type).
    pub fn is_empty_array(&self) -> bool {
        match self {
            ParamValue::ByteArray(a) => a.is_empty(),
            ParamValue::BooleanArray(a) => a.is_empty(),
            ParamValue::IntegerArray(a) => a.is_empty(),
            ParamValue::DoubleArray(a) => a.is_empty(),
            ParamValue::StringArray(a) => a.is_empty(),
            _ => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn types_carry_the_rcl_interfaces_constants() {
        assert_eq!(ParamValue::NotSet.param_type() as u8, 0);
        assert_eq!(ParamValue::Boolean(true).param_type() as u8, 1);
        assert_eq!(ParamValue::StringArray(vec![]).param_type() as u8, 9);
        assert_eq!(ParamValue::Double(1.5).describe(), "double 1.5");
        assert!(ParamValue::IntegerArray(vec![]).is_empty_array());
        assert!(!ParamValue::Integer(0).is_empty_array());
    }
}
