//! YAML -> ROS parameter values (as `-p name:=value` and parameter files type them) and
//! Nav2-style parameter files (`node:` / `/**:` -> `ros__parameters:`, nested keys flattened with dots).

use crate::value::ParamValue;
use serde_yaml_ng::Value;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// A parameter value or file that cannot be used.
#[derive(Debug, Error)]
pub enum YamlError {
    /// The text is not YAML.
    #[error("{origin}: not valid YAML: {message}")]
    Syntax {
        /// Where it came from (`-p name:=...`, a file path).
        origin: String,
        /// The parser's message (with line and column).
        message: String,
    },
    /// The value has no ROS parameter type.
    #[error("{origin}: parameter `{name}`: {reason}")]
    BadValue {
        /// Where it came from.
        origin: String,
        /// The parameter.
        name: String,
        /// Why.
        reason: String,
    },
    /// The file's layout is not `node: ros__parameters: {...}`.
    #[error("{origin}: {reason}")]
    Layout {
        /// The file.
        origin: String,
        /// What is wrong, naming the key.
        reason: String,
    },
    /// The file was refused before parsing: not a regular file, too large, nested too deep.
    #[error("{path}: {reason}")]
    Input {
        /// The file.
        path: std::path::PathBuf,
        /// Which bound it broke (the message names the limit).
        reason: crate::input::InputError,
    },
    /// The file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What the OS said.
        source: std::io::Error,
    },
}

/// Parses `text` as YAML and types it as rcl does: bool, integer, double, string, or a
/// homogeneous array of those (integers mixed with doubles give a double array).
pub fn parse_value(text: &str, name: &str, origin: &str) -> Result<ParamValue, YamlError> {
    let v: Value = serde_yaml_ng::from_str(text).map_err(|e| YamlError::Syntax {
        origin: origin.to_string(),
        message: e.to_string(),
    })?;
    yaml_to_value(&v, name, origin)
}

/// Converts one YAML leaf (scalar or sequence) to a parameter value.
pub fn yaml_to_value(v: &Value, name: &str, origin: &str) -> Result<ParamValue, YamlError> {
    let bad = |reason: String| YamlError::BadValue {
        origin: origin.to_string(),
        name: name.to_string(),
        reason,
    };
    match v {
        Value::Bool(b) => Ok(ParamValue::Boolean(*b)),
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                Ok(ParamValue::Integer(i))
            } else if let Some(f) = n.as_f64() {
                if n.is_u64() {
                    Err(bad(format!("integer {n} does not fit in int64")))
                } else {
                    Ok(ParamValue::Double(f))
                }
            } else {
                Err(bad(format!("number {n} is not representable")))
            }
        }
        Value::String(s) => Ok(ParamValue::String(s.clone())),
        Value::Sequence(items) => seq_to_value(items).map_err(bad),
        Value::Null => Err(bad("empty value (null) has no parameter type".to_string())),
        Value::Mapping(_) => Err(bad("a mapping is not a parameter value".to_string())),
        Value::Tagged(t) => yaml_to_value(&t.value, name, origin),
    }
}

fn seq_to_value(items: &[Value]) -> Result<ParamValue, String> {
    if items.is_empty() {
        // Untyped; the typed layer accepts an empty array for any array parameter.
        return Ok(ParamValue::StringArray(Vec::new()));
    }
    if items.iter().all(|v| matches!(v, Value::Bool(_))) {
        return Ok(ParamValue::BooleanArray(
            items.iter().filter_map(Value::as_bool).collect(),
        ));
    }
    if items.iter().all(|v| v.as_i64().is_some()) {
        return Ok(ParamValue::IntegerArray(
            items.iter().filter_map(Value::as_i64).collect(),
        ));
    }
    if items.iter().all(|v| matches!(v, Value::Number(_))) {
        return Ok(ParamValue::DoubleArray(
            items.iter().filter_map(Value::as_f64).collect(),
        ));
    }
    if items.iter().all(|v| matches!(v, Value::String(_))) {
        return Ok(ParamValue::StringArray(
            items.iter().filter_map(|v| v.as_str().map(str::to_string)).collect(),
        ));
    }
    Err("array items must all be of one type (bool, integer, double or string)".to_string())
}

/// One node section of a parameter file: the node-name pattern and its flattened parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct FileSection {
    /// Absolute node-name pattern (`/**`, `/controller_server`, `/ns/*`).
    pub pattern: String,
    /// `(dotted.name, value)` in file order.
    pub params: Vec<(String, ParamValue)>,
}

/// Parses a parameter file's text (Nav2/rcl layout).
pub fn parse_params_text(text: &str, origin: &str) -> Result<Vec<FileSection>, YamlError> {
    let root: Value = serde_yaml_ng::from_str(text).map_err(|e| YamlError::Syntax {
        origin: origin.to_string(),
        message: e.to_string(),
    })?;
    let layout = |reason: String| YamlError::Layout {
        origin: origin.to_string(),
        reason,
    };
    let Value::Mapping(map) = root else {
        if root.is_null() {
            return Ok(Vec::new());
        }
        return Err(layout("the top level must be a mapping of node names".to_string()));
    };
    let mut out = Vec::new();
    for (k, v) in &map {
        let key = key_str(k).ok_or_else(|| layout(format!("node key {k:?} is not a string")))?;
        walk_nodes(&[key], v, origin, &mut out)?;
    }
    Ok(out)
}

fn key_str(k: &Value) -> Option<String> {
    match k {
        Value::String(s) => Some(s.clone()),
        Value::Number(n) => Some(n.to_string()),
        Value::Bool(b) => Some(b.to_string()),
        _ => None,
    }
}

fn walk_nodes(path: &[String], v: &Value, origin: &str, out: &mut Vec<FileSection>) -> Result<(), YamlError> {
    let layout = |reason: String| YamlError::Layout {
        origin: origin.to_string(),
        reason,
    };
    let here = path.join("/");
    let Value::Mapping(map) = v else {
        return Err(layout(format!(
            "`{here}`: expected `ros__parameters:` (or a nested node name) under it"
        )));
    };
    for (k, child) in map {
        let key = key_str(k).ok_or_else(|| layout(format!("`{here}`: key {k:?} is not a string")))?;
        if key == "ros__parameters" {
            let mut params = Vec::new();
            flatten(child, "", origin, &mut params)?;
            let joined = path.iter().map(|p| p.trim_matches('/')).collect::<Vec<_>>().join("/");
            out.push(FileSection {
                pattern: format!("/{joined}"),
                params,
            });
        } else {
            let mut p = path.to_vec();
            p.push(key);
            walk_nodes(&p, child, origin, out)?;
        }
    }
    Ok(())
}

fn flatten(v: &Value, prefix: &str, origin: &str, out: &mut Vec<(String, ParamValue)>) -> Result<(), YamlError> {
    match v {
        Value::Mapping(map) => {
            for (k, child) in map {
                let key = key_str(k).ok_or_else(|| YamlError::Layout {
                    origin: origin.to_string(),
                    reason: format!("parameter key {k:?} under `{prefix}` is not a string"),
                })?;
                let name = if prefix.is_empty() {
                    key
                } else {
                    format!("{prefix}.{key}")
                };
                flatten(child, &name, origin, out)?;
            }
            Ok(())
        }
        Value::Null if prefix.is_empty() => Ok(()),
        leaf => {
            out.push((prefix.to_string(), yaml_to_value(leaf, prefix, origin)?));
            Ok(())
        }
    }
}

/// A parameter file larger than this is refused before it is read (Nav2's full params file is ~20 KB).
pub const MAX_PARAMS_FILE_BYTES: u64 = 4 << 20;
/// Collections in a parameter file nest at most this deep.
pub const MAX_PARAMS_FILE_NESTING: usize = 64;

/// Reads and parses a parameter file (a regular file within [`MAX_PARAMS_FILE_BYTES`]).
pub fn load_params_file(path: &Path) -> Result<Vec<FileSection>, YamlError> {
    use crate::input::{check_yaml_depth, read_text_file, InputError};
    let refused = |reason| YamlError::Input {
        path: path.to_path_buf(),
        reason,
    };
    let text = read_text_file(path, MAX_PARAMS_FILE_BYTES).map_err(|e| match e {
        InputError::Io(source) => YamlError::Io {
            path: path.to_path_buf(),
            source,
        },
        other => refused(other),
    })?;
    check_yaml_depth(&text, MAX_PARAMS_FILE_NESTING).map_err(refused)?;
    parse_params_text(&text, &path.display().to_string())
}

/// Does the node-name pattern (`/**`, `/*/node`, `/ns/node`) match the fully qualified node name?
/// `*` matches one token, `**` any number (also none).
pub fn pattern_matches(pattern: &str, node_fqn: &str) -> bool {
    let pat: Vec<&str> = pattern.split('/').filter(|s| !s.is_empty()).collect();
    let name: Vec<&str> = node_fqn.split('/').filter(|s| !s.is_empty()).collect();
    fn m(p: &[&str], n: &[&str]) -> bool {
        match (p.first(), n.first()) {
            (None, None) => true,
            (Some(&"**"), _) => m(&p[1..], n) || (!n.is_empty() && m(p, &n[1..])),
            (Some(&"*"), Some(_)) => m(&p[1..], &n[1..]),
            (Some(a), Some(b)) => a == b && m(&p[1..], &n[1..]),
            _ => false,
        }
    }
    m(&pat, &name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_are_yaml_typed() {
        let p = |s: &str| parse_value(s, "x", "-p").unwrap();
        assert_eq!(p("true"), ParamValue::Boolean(true));
        assert_eq!(p("3"), ParamValue::Integer(3));
        assert_eq!(p("-3"), ParamValue::Integer(-3));
        assert_eq!(p("0.5"), ParamValue::Double(0.5));
        assert_eq!(p("1e3"), ParamValue::Double(1000.0));
        assert_eq!(p("hello"), ParamValue::String("hello".into()));
        assert_eq!(p("'3'"), ParamValue::String("3".into()));
        assert_eq!(p("[1, 2]"), ParamValue::IntegerArray(vec![1, 2]));
        assert_eq!(p("[1, 2.5]"), ParamValue::DoubleArray(vec![1.0, 2.5]));
        assert_eq!(p("[a, b]"), ParamValue::StringArray(vec!["a".into(), "b".into()]));
        assert_eq!(p("[true, false]"), ParamValue::BooleanArray(vec![true, false]));
        assert!(parse_value("[1, a]", "x", "-p")
            .unwrap_err()
            .to_string()
            .contains("`x`"));
        assert!(parse_value("{a: 1}", "x", "-p").is_err());
        assert!(parse_value("", "x", "-p").is_err());
    }

    #[test]
    fn nav2_layout_flattens_and_matches() {
        let text = "
/**:
  ros__parameters:
    use_sim_time: true
controller_server:
  ros__parameters:
    controller_frequency: 20.0
    FollowPath:
      plugin: \"dwb\"
      max_vel_x: 0.26
      limits: [1, 2, 3]
robot1:
  local_costmap:
    ros__parameters:
      resolution: 0.05
/robot2/bt_navigator:
  ros__parameters:
    default_nav_to_pose_bt_xml: ''
";
        let s = parse_params_text(text, "f.yaml").unwrap();
        assert_eq!(s.len(), 4);
        assert_eq!(s[0].pattern, "/**");
        assert_eq!(
            s[0].params,
            vec![("use_sim_time".to_string(), ParamValue::Boolean(true))]
        );
        assert_eq!(s[1].pattern, "/controller_server");
        let names: Vec<_> = s[1].params.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            [
                "controller_frequency",
                "FollowPath.plugin",
                "FollowPath.max_vel_x",
                "FollowPath.limits"
            ]
        );
        assert_eq!(s[1].params[3].1, ParamValue::IntegerArray(vec![1, 2, 3]));
        assert_eq!(s[2].pattern, "/robot1/local_costmap");
        assert_eq!(s[3].pattern, "/robot2/bt_navigator");

        assert!(pattern_matches("/**", "/a/b"));
        assert!(pattern_matches("/**", "/a"));
        assert!(pattern_matches("/controller_server", "/controller_server"));
        assert!(!pattern_matches("/controller_server", "/ns/controller_server"));
        assert!(pattern_matches("/**/controller_server", "/ns/controller_server"));
        assert!(pattern_matches("/*/n", "/ns/n"));
        assert!(!pattern_matches("/*/n", "/n"));
        assert!(!pattern_matches("/a/b", "/a/c"));
    }

    #[test]
    fn bad_files_name_the_key() {
        let e = parse_params_text("node:\n  foo: 1\n", "f.yaml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("f.yaml") && e.contains("node/foo"), "{e}");
        let e = parse_params_text("n:\n  ros__parameters:\n    k: [1, x]\n", "f.yaml")
            .unwrap_err()
            .to_string();
        assert!(e.contains("`k`"), "{e}");
        let e = parse_params_text("n: [\n", "f.yaml").unwrap_err().to_string();
        assert!(e.contains("not valid YAML"), "{e}");
    }
}
