//! `--ros-args` command-line parsing as rcl does it: `-r`, `-p`, `--params-file`, `--log-level`,
//! `-e`, the rosout/stdout log flags, several `--ros-args` sections each ended by `--`.

use crate::names::RemapRule;
use crate::value::ParamValue;
use crate::yaml::{self, YamlError};
use std::path::PathBuf;
use thiserror::Error;

/// A command line that cannot be used; the message names the argument.
#[derive(Debug, Error)]
pub enum ArgsError {
    /// An argument inside `--ros-args` that rcl does not know.
    #[error("unknown ROS argument `{0}` (known: -r/--remap, -p/--param, --params-file, --log-level, -e/--enclave, --log-config-file, --[enable|disable]-{{rosout,stdout,external-lib}}-logs; end the ROS arguments with `--`)")]
    Unknown(String),
    /// A flag without its value.
    #[error("ROS argument `{0}` needs a value")]
    MissingValue(String),
    /// A `-r`/`-p` rule that is not `name:=value`.
    #[error("ROS argument `{flag} {rule}`: {reason}")]
    BadRule {
        /// The flag.
        flag: String,
        /// The rule text.
        rule: String,
        /// Why.
        reason: String,
    },
    /// A `-p` value that is not a parameter value.
    #[error(transparent)]
    Value(#[from] YamlError),
}

/// Log severity (rcl's names; `fatal` maps to error in tracing).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum LogLevel {
    /// debug
    Debug,
    /// info
    Info,
    /// warn
    Warn,
    /// error
    Error,
    /// fatal
    Fatal,
}

impl LogLevel {
    /// Parses `debug|info|warn|error|fatal` (any case; also `warning`).
    pub fn parse(s: &str) -> Option<Self> {
        match s.to_ascii_lowercase().as_str() {
            "debug" => Some(LogLevel::Debug),
            "info" => Some(LogLevel::Info),
            "warn" | "warning" => Some(LogLevel::Warn),
            "error" => Some(LogLevel::Error),
            "fatal" => Some(LogLevel::Fatal),
            _ => None,
        }
    }
    /// The tracing filter word.
    pub fn as_filter(&self) -> &'static str {
        match self {
            LogLevel::Debug => "debug",
            LogLevel::Info => "info",
            LogLevel::Warn => "warn",
            LogLevel::Error | LogLevel::Fatal => "error",
        }
    }
}

/// Where parameter overrides come from, in command-line order (later wins, as in rcl).
#[derive(Debug, Clone, PartialEq)]
pub enum ParamSource {
    /// `--params-file FILE`.
    File(PathBuf),
    /// `-p [node:]name:=value`.
    Value {
        /// Only for this node base name.
        node: Option<String>,
        /// Parameter name.
        name: String,
        /// Typed value.
        value: ParamValue,
    },
}

/// The parsed command line.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RosArgs {
    /// Topic/service remaps (`__node`/`__ns` rules excluded).
    pub remaps: Vec<RemapRule>,
    /// `-r [node:]__node:=name` (the node filter, the new name); last wins.
    pub node_name: Vec<(Option<String>, String)>,
    /// `-r [node:]__ns:=/ns`; last wins.
    pub namespace: Vec<(Option<String>, String)>,
    /// Parameter files and values in order.
    pub params: Vec<ParamSource>,
    /// `--log-level [logger:=]level` (logger `None` = default level).
    pub log_levels: Vec<(Option<String>, LogLevel)>,
    /// `-e/--enclave`.
    pub enclave: Option<String>,
    /// `--log-config-file`.
    pub log_config_file: Option<PathBuf>,
    /// rosout publishing (`--enable-rosout-logs`/`--disable-rosout-logs`).
    pub rosout_logs: Option<bool>,
    /// stdout logging.
    pub stdout_logs: Option<bool>,
    /// External-library logging.
    pub external_lib_logs: Option<bool>,
    /// Arguments outside `--ros-args` sections (the program's own arguments), in order.
    pub user_args: Vec<String>,
}

fn split_rule(flag: &str, rule: &str) -> Result<(Option<String>, String, String), ArgsError> {
    let bad = |reason: &str| ArgsError::BadRule {
        flag: flag.to_string(),
        rule: rule.to_string(),
        reason: reason.into(),
    };
    let (lhs, rhs) = rule.split_once(":=").ok_or_else(|| bad("expected `name:=value`"))?;
    // `node:name:=value`: a single `:` in the left side separates the node name.
    let (node, name) = match lhs.split_once(':') {
        Some((node, name)) => (Some(node.to_string()), name.to_string()),
        None => (None, lhs.to_string()),
    };
    if name.is_empty() {
        return Err(bad("empty name before `:=`"));
    }
    if node.as_deref() == Some("") {
        return Err(bad("empty node name before `:`"));
    }
    Ok((node, name, rhs.to_string()))
}

impl RosArgs {
    /// Parses arguments **without** the program name.
    pub fn parse<I, S>(args: I) -> Result<RosArgs, ArgsError>
    where
        I: IntoIterator<Item = S>,
        S: Into<String>,
    {
        let mut out = RosArgs::default();
        let mut it = args.into_iter().map(Into::into);
        let mut in_ros = false;
        while let Some(a) = it.next() {
            if !in_ros {
                if a == "--ros-args" {
                    in_ros = true;
                } else {
                    out.user_args.push(a);
                }
                continue;
            }
            let mut value = |flag: &str| it.next().ok_or_else(|| ArgsError::MissingValue(flag.to_string()));
            match a.as_str() {
                "--ros-args" => {}
                "--" => in_ros = false,
                "-r" | "--remap" => {
                    let rule = value(&a)?;
                    let (node, from, to) = split_rule(&a, &rule)?;
                    if to.is_empty() {
                        return Err(ArgsError::BadRule {
                            flag: a,
                            rule,
                            reason: "empty replacement".into(),
                        });
                    }
                    match from.as_str() {
                        "__node" | "__name" => out.node_name.push((node, to)),
                        "__ns" => out.namespace.push((node, to)),
                        f if f.starts_with("__") => {
                            return Err(ArgsError::BadRule {
                                flag: a,
                                rule,
                                reason: format!("unknown special name `{f}` (known: __node, __ns)"),
                            })
                        }
                        _ => out.remaps.push(RemapRule { node, from, to }),
                    }
                }
                "-p" | "--param" => {
                    let rule = value(&a)?;
                    let (node, name, text) = split_rule(&a, &rule)?;
                    let v = yaml::parse_value(&text, &name, &format!("{a} {rule}"))?;
                    out.params.push(ParamSource::Value { node, name, value: v });
                }
                "--params-file" => out.params.push(ParamSource::File(PathBuf::from(value(&a)?))),
                "--log-level" => {
                    let spec = value(&a)?;
                    let (logger, level) = match spec.split_once(":=") {
                        Some((l, v)) => (Some(l.to_string()), v.to_string()),
                        None => (None, spec.clone()),
                    };
                    let level = LogLevel::parse(&level).ok_or_else(|| ArgsError::BadRule {
                        flag: a.clone(),
                        rule: spec.clone(),
                        reason: "level must be one of debug, info, warn, error, fatal".into(),
                    })?;
                    out.log_levels.push((logger, level));
                }
                "-e" | "--enclave" => out.enclave = Some(value(&a)?),
                "--log-config-file" => out.log_config_file = Some(PathBuf::from(value(&a)?)),
                "--log-file-name" => {
                    value(&a)?;
                }
                "--enable-rosout-logs" => out.rosout_logs = Some(true),
                "--disable-rosout-logs" => out.rosout_logs = Some(false),
                "--enable-stdout-logs" => out.stdout_logs = Some(true),
                "--disable-stdout-logs" => out.stdout_logs = Some(false),
                "--enable-external-lib-logs" => out.external_lib_logs = Some(true),
                "--disable-external-lib-logs" => out.external_lib_logs = Some(false),
                _ => return Err(ArgsError::Unknown(a)),
            }
        }
        Ok(out)
    }

    /// The node name after `__node` rules for a node whose default name is `default_name`.
    pub fn node_name_for(&self, default_name: &str) -> String {
        self.node_name
            .iter()
            .rev()
            .find(|(n, _)| n.as_deref().is_none_or(|n| n == default_name))
            .map(|(_, v)| v.clone())
            .unwrap_or_else(|| default_name.to_string())
    }

    /// The namespace after `__ns` rules (default `/`).
    pub fn namespace_for(&self, default_name: &str) -> String {
        self.namespace
            .iter()
            .rev()
            .find(|(n, _)| n.as_deref().is_none_or(|n| n == default_name))
            .map(|(_, v)| v.clone())
            .unwrap_or_else(|| "/".to_string())
    }

    /// The default log level (`--log-level LEVEL` without a logger name; last wins).
    pub fn default_log_level(&self) -> Option<LogLevel> {
        self.log_levels.iter().rev().find(|(l, _)| l.is_none()).map(|(_, v)| *v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rcl_style_arguments() {
        let a = RosArgs::parse([
            "input.yaml",
            "--ros-args",
            "-r",
            "cmd_vel:=/robot/cmd_vel",
            "--remap",
            "__node:=ctl2",
            "-r",
            "__ns:=/robot",
            "-p",
            "rate_hz:=50",
            "--param",
            "ctl2:names:=[a, b]",
            "--params-file",
            "/tmp/p.yaml",
            "--log-level",
            "debug",
            "--log-level",
            "rustdds:=error",
            "--disable-rosout-logs",
            "--",
            "--verbose",
        ])
        .unwrap();
        assert_eq!(a.user_args, ["input.yaml", "--verbose"]);
        assert_eq!(
            a.remaps,
            vec![RemapRule {
                node: None,
                from: "cmd_vel".into(),
                to: "/robot/cmd_vel".into()
            }]
        );
        assert_eq!(a.node_name_for("ctl"), "ctl2");
        assert_eq!(a.namespace_for("ctl"), "/robot");
        assert_eq!(
            a.params,
            vec![
                ParamSource::Value {
                    node: None,
                    name: "rate_hz".into(),
                    value: ParamValue::Integer(50)
                },
                ParamSource::Value {
                    node: Some("ctl2".into()),
                    name: "names".into(),
                    value: ParamValue::StringArray(vec!["a".into(), "b".into()])
                },
                ParamSource::File("/tmp/p.yaml".into()),
            ]
        );
        assert_eq!(a.default_log_level(), Some(LogLevel::Debug));
        assert_eq!(a.log_levels[1], (Some("rustdds".into()), LogLevel::Error));
        assert_eq!(a.rosout_logs, Some(false));
    }

    #[test]
    fn node_specific_name_rules() {
        let a = RosArgs::parse(["--ros-args", "-r", "other:__node:=x", "-r", "me:__ns:=/n"]).unwrap();
        assert_eq!(a.node_name_for("me"), "me");
        assert_eq!(a.node_name_for("other"), "x");
        assert_eq!(a.namespace_for("me"), "/n");
        assert_eq!(a.namespace_for("other"), "/");
    }

    #[test]
    fn errors_name_the_argument() {
        let e = RosArgs::parse(["--ros-args", "--bogus"]).unwrap_err().to_string();
        assert!(e.contains("`--bogus`"), "{e}");
        let e = RosArgs::parse(["--ros-args", "-r"]).unwrap_err().to_string();
        assert!(e.contains("`-r` needs a value"), "{e}");
        let e = RosArgs::parse(["--ros-args", "-p", "x=1"]).unwrap_err().to_string();
        assert!(e.contains("x=1") && e.contains(":="), "{e}");
        let e = RosArgs::parse(["--ros-args", "-p", "x:=[1, a]"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("`x`"), "{e}");
        let e = RosArgs::parse(["--ros-args", "--log-level", "loud"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("loud"), "{e}");
        let e = RosArgs::parse(["--ros-args", "-r", "__foo:=x"])
            .unwrap_err()
            .to_string();
        assert!(e.contains("__foo"), "{e}");
        // outside --ros-args, anything goes (the program's own arguments)
        assert_eq!(RosArgs::parse(["--bogus"]).unwrap().user_args, ["--bogus"]);
    }
}
