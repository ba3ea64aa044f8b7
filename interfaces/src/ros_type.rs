//! Rust type -> ROS field type text (`f32` -> `float32`, `Vec<T>` -> `T[]`), and the fixed 36-element covariance array.

use serde::de::{self, SeqAccess, Visitor};
use serde::ser::SerializeTuple;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;

/// The ROS type of a field, as written in `.msg` files.
pub trait RosType {
    /// e.g. `float64`, `string`, `geometry_msgs/Pose`, `float32[]`.
    fn ros_type() -> String;
}

macro_rules! prim {
    ($($t:ty => $n:literal),*) => { $( impl RosType for $t { fn ros_type() -> String { $n.to_string() } } )* };
}
prim!(bool => "bool", i8 => "int8", u8 => "uint8", i16 => "int16", u16 => "uint16", i32 => "int32",
      u32 => "uint32", i64 => "int64", u64 => "uint64", f32 => "float32", f64 => "float64", String => "string");

impl<T: RosType> RosType for Vec<T> {
    fn ros_type() -> String {
        format!("{}[]", T::ros_type())
    }
}

impl RosType for ros2_client::action::GoalId {
    fn ros_type() -> String {
        "unique_identifier_msgs/UUID".to_string()
    }
}

/// A row-major 6x6 covariance (`float64[36]`), sent without a length prefix as CDR fixed arrays are.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Covariance36(pub [f64; 36]);

impl Default for Covariance36 {
    fn default() -> Self {
        Covariance36([0.0; 36])
    }
}

impl RosType for Covariance36 {
    fn ros_type() -> String {
        "float64[36]".to_string()
    }
}

impl Serialize for Covariance36 {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut t = s.serialize_tuple(36)?;
        for v in &self.0 {
            t.serialize_element(v)?;
        }
        t.end()
    }
}

impl<'de> Deserialize<'de> for Covariance36 {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Covariance36;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("36 float64 values")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Covariance36, A::Error> {
                let mut out = [0.0; 36];
                for (i, slot) in out.iter_mut().enumerate() {
                    *slot = seq.next_element()?.ok_or_else(|| de::Error::invalid_length(i, &self))?;
                }
                Ok(Covariance36(out))
            }
        }
        d.deserialize_tuple(36, V)
    }
}
