//! [`params::ParamValue`] to and from the wire (`rcl_interfaces/msg/ParameterValue`, ros2-client's
//! types): the only place the two meet.

use params::ParamValue;
use ros2_client::parameters::raw;
use ros2_client::ParameterValue;

/// Our value as ros2-client's.
pub fn to_ros(v: &ParamValue) -> ParameterValue {
    match v.clone() {
        ParamValue::NotSet => ParameterValue::NotSet,
        ParamValue::Boolean(b) => ParameterValue::Boolean(b),
        ParamValue::Integer(i) => ParameterValue::Integer(i),
        ParamValue::Double(d) => ParameterValue::Double(d),
        ParamValue::String(s) => ParameterValue::String(s),
        ParamValue::ByteArray(a) => ParameterValue::ByteArray(a),
        ParamValue::BooleanArray(a) => ParameterValue::BooleanArray(a),
        ParamValue::IntegerArray(a) => ParameterValue::IntegerArray(a),
        ParamValue::DoubleArray(a) => ParameterValue::DoubleArray(a),
        ParamValue::StringArray(a) => ParameterValue::StringArray(a),
    }
}

/// ros2-client's value as ours.
pub fn from_ros(v: ParameterValue) -> ParamValue {
    match v {
        ParameterValue::NotSet => ParamValue::NotSet,
        ParameterValue::Boolean(b) => ParamValue::Boolean(b),
        ParameterValue::Integer(i) => ParamValue::Integer(i),
        ParameterValue::Double(d) => ParamValue::Double(d),
        ParameterValue::String(s) => ParamValue::String(s),
        ParameterValue::ByteArray(a) => ParamValue::ByteArray(a),
        ParameterValue::BooleanArray(a) => ParamValue::BooleanArray(a),
        ParameterValue::IntegerArray(a) => ParamValue::IntegerArray(a),
        ParameterValue::DoubleArray(a) => ParamValue::DoubleArray(a),
        ParameterValue::StringArray(a) => ParamValue::StringArray(a),
    }
}

/// Our value as the wire struct.
pub fn to_wire(v: &ParamValue) -> raw::ParameterValue {
    to_ros(v).into()
}

/// The wire struct as our value.
pub fn from_wire(v: raw::ParameterValue) -> ParamValue {
    from_ros(ParameterValue::from(v))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_variant_survives_the_wire() {
        let all = [
            ParamValue::NotSet,
            ParamValue::Boolean(true),
            ParamValue::Integer(-3),
            ParamValue::Double(0.25),
            ParamValue::String("odom".into()),
            ParamValue::ByteArray(vec![1, 2]),
            ParamValue::BooleanArray(vec![true, false]),
            ParamValue::IntegerArray(vec![1, 2, 3]),
            ParamValue::DoubleArray(vec![0.5]),
            ParamValue::StringArray(vec!["a".into()]),
        ];
        for v in all {
            assert_eq!(from_wire(to_wire(&v)), v);
            assert_eq!(to_ros(&v).to_parameter_type() as u8, v.param_type() as u8, "{v:?}");
        }
    }
}
