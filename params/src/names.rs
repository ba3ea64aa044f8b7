//! ROS 2 name resolution done by us (ros2-client does not): node namespaces, `~/` private names,
//! `{node}`/`{ns}` substitutions and `-r from:=to` remap rules, always producing absolute names.

use thiserror::Error;

/// A name that cannot be used, with the reason.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum NameError {
    /// The name (or one of its tokens) is not a valid ROS name.
    #[error("invalid name `{name}`: {reason}")]
    Invalid {
        /// The offending name.
        name: String,
        /// Why.
        reason: String,
    },
}

fn invalid(name: &str, reason: impl Into<String>) -> NameError {
    NameError::Invalid {
        name: name.to_string(),
        reason: reason.into(),
    }
}

/// Checks a node base name (`[A-Za-z_][A-Za-z0-9_]*`).
pub fn validate_node_name(name: &str) -> Result<(), NameError> {
    if name.is_empty() {
        return Err(invalid(name, "a node name must not be empty"));
    }
    validate_token(name, name)
}

fn validate_token(token: &str, whole: &str) -> Result<(), NameError> {
    if token.is_empty() {
        return Err(invalid(whole, "empty token (repeated or trailing `/`)"));
    }
    if token.starts_with(|c: char| c.is_ascii_digit()) {
        return Err(invalid(whole, format!("token `{token}` starts with a digit")));
    }
    if let Some(c) = token.chars().find(|c| !(c.is_ascii_alphanumeric() || *c == '_')) {
        return Err(invalid(
            whole,
            format!("character `{c}` is not allowed (only A-Z a-z 0-9 _ and /)"),
        ));
    }
    Ok(())
}

/// Checks an absolute name (`/` or `/a/b_c`).
pub fn validate_absolute(name: &str) -> Result<(), NameError> {
    let Some(rest) = name.strip_prefix('/') else {
        return Err(invalid(name, "not absolute (must start with `/`)"));
    };
    if rest.is_empty() {
        return Ok(());
    }
    rest.split('/').try_for_each(|t| validate_token(t, name))
}

/// Normalises a namespace: `""`, `"/"` -> `"/"`; `"ns"` -> `"/ns"`; strips one trailing `/`.
pub fn normalize_namespace(ns: &str) -> Result<String, NameError> {
    let trimmed = ns.strip_suffix('/').filter(|s| !s.is_empty()).unwrap_or(ns);
    let abs = if trimmed.is_empty() || trimmed == "/" {
        "/".to_string()
    } else if trimmed.starts_with('/') {
        trimmed.to_string()
    } else {
        format!("/{trimmed}")
    };
    validate_absolute(&abs)?;
    Ok(abs)
}

/// A remap rule `from:=to` (optionally only for one node: `node:from:=to`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RemapRule {
    /// Only apply to the node with this base name (`None` = every node).
    pub node: Option<String>,
    /// Name to match (as written; resolved against the node before matching).
    pub from: String,
    /// Replacement (as written; resolved against the node).
    pub to: String,
}

/// Resolves names for one node: expands, then applies remaps, giving absolute names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NameResolver {
    node_name: String,
    namespace: String,
    remaps: Vec<RemapRule>,
}

impl NameResolver {
    /// A resolver for node `node_name` in `namespace` with these remap rules (first match wins, as in rcl).
    pub fn new(node_name: &str, namespace: &str, remaps: Vec<RemapRule>) -> Result<Self, NameError> {
        validate_node_name(node_name)?;
        let namespace = normalize_namespace(namespace)?;
        Ok(NameResolver {
            node_name: node_name.to_string(),
            namespace,
            remaps,
        })
    }

    /// The node's base name.
    pub fn node_name(&self) -> &str {
        &self.node_name
    }

    /// The node's namespace (absolute, `/` at the root).
    pub fn namespace(&self) -> &str {
        &self.namespace
    }

    /// The node's fully qualified name (`/ns/node`).
    pub fn fully_qualified_node_name(&self) -> String {
        join(&self.namespace, &self.node_name)
    }

    /// Expands `name` to an absolute name without remapping: `/x` stays, `x` -> `/ns/x`,
    /// `~` / `~/x` -> `/ns/node[/x]`, `{node}` and `{ns}`/`{namespace}` are substituted.
    pub fn expand(&self, name: &str) -> Result<String, NameError> {
        if name.is_empty() {
            return Err(invalid(name, "a name must not be empty"));
        }
        let ns_sub = if self.namespace == "/" {
            ""
        } else {
            self.namespace.as_str()
        };
        let substituted = name
            .replace("{node}", &self.node_name)
            .replace("{namespace}", ns_sub)
            .replace("{ns}", ns_sub);
        if substituted.contains('{') || substituted.contains('}') {
            return Err(invalid(
                name,
                "unknown or unbalanced `{...}` substitution (known: {node}, {ns}, {namespace})",
            ));
        }
        let fqn = self.fully_qualified_node_name();
        let expanded = if substituted == "~" {
            fqn
        } else if let Some(rest) = substituted.strip_prefix("~/") {
            join(&fqn, rest)
        } else if substituted.starts_with('~') {
            return Err(invalid(name, "`~` must be followed by `/` (write `~/name`)"));
        } else if substituted.starts_with('/') {
            substituted
        } else {
            join(&self.namespace, &substituted)
        };
        if expanded.len() > 1 && expanded.ends_with('/') {
            return Err(invalid(name, "a name must not end with `/`"));
        }
        validate_absolute(&expanded).map_err(|e| match e {
            NameError::Invalid { reason, .. } => invalid(name, reason),
        })?;
        if expanded == "/" {
            return Err(invalid(name, "`/` alone is not a topic or service name"));
        }
        Ok(expanded)
    }

    /// Expands `name` and applies the first remap rule whose expanded `from` equals it.
    pub fn resolve(&self, name: &str) -> Result<String, NameError> {
        let expanded = self.expand(name)?;
        for rule in &self.remaps {
            if rule.node.as_deref().is_some_and(|n| n != self.node_name) {
                continue;
            }
            if self.expand(&rule.from)? == expanded {
                return self.expand(&rule.to);
            }
        }
        Ok(expanded)
    }
}

fn join(ns: &str, rest: &str) -> String {
    if ns == "/" {
        format!("/{rest}")
    } else {
        format!("{ns}/{rest}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(node: &str, ns: &str, remaps: &[(&str, &str)]) -> NameResolver {
        let rules = remaps
            .iter()
            .map(|(f, t)| RemapRule {
                node: None,
                from: f.to_string(),
                to: t.to_string(),
            })
            .collect();
        NameResolver::new(node, ns, rules).unwrap()
    }

    #[test]
    fn relative_private_absolute() {
        let root = r("ctl", "/", &[]);
        assert_eq!(root.resolve("cmd_vel").unwrap(), "/cmd_vel");
        assert_eq!(root.resolve("/odom").unwrap(), "/odom");
        assert_eq!(root.resolve("~/state").unwrap(), "/ctl/state");
        assert_eq!(root.resolve("~").unwrap(), "/ctl");
        let ns = r("ctl", "/robot1", &[]);
        assert_eq!(ns.resolve("cmd_vel").unwrap(), "/robot1/cmd_vel");
        assert_eq!(ns.resolve("a/b").unwrap(), "/robot1/a/b");
        assert_eq!(ns.resolve("/tf").unwrap(), "/tf");
        assert_eq!(ns.resolve("~/x").unwrap(), "/robot1/ctl/x");
        assert_eq!(ns.resolve("{node}/x").unwrap(), "/robot1/ctl/x");
        assert_eq!(ns.resolve("{ns}/y").unwrap(), "/robot1/y");
        assert_eq!(root.resolve("{ns}/y").unwrap(), "/y");
        assert_eq!(ns.fully_qualified_node_name(), "/robot1/ctl");
    }

    #[test]
    fn remaps_match_resolved_names() {
        let ns = r(
            "ctl",
            "/robot1",
            &[("cmd_vel", "/nav/cmd_vel"), ("/odom", "odom_filtered"), ("~/x", "y")],
        );
        assert_eq!(ns.resolve("cmd_vel").unwrap(), "/nav/cmd_vel");
        assert_eq!(ns.resolve("/robot1/cmd_vel").unwrap(), "/nav/cmd_vel");
        assert_eq!(ns.resolve("/odom").unwrap(), "/robot1/odom_filtered");
        assert_eq!(ns.resolve("odom").unwrap(), "/robot1/odom");
        assert_eq!(ns.resolve("~/x").unwrap(), "/robot1/y");
        // first rule wins
        let first = r("n", "/", &[("a", "b"), ("a", "c")]);
        assert_eq!(first.resolve("a").unwrap(), "/b");
        // node-specific rules
        let rules = vec![RemapRule {
            node: Some("other".into()),
            from: "a".into(),
            to: "b".into(),
        }];
        assert_eq!(NameResolver::new("n", "/", rules).unwrap().resolve("a").unwrap(), "/a");
    }

    #[test]
    fn bad_names_are_refused_with_reason() {
        let n = r("n", "/", &[]);
        for bad in ["", "a//b", "a/", "1abc", "a-b", "~x", "{bogus}/a", "/"] {
            let e = n.resolve(bad).unwrap_err();
            assert!(e.to_string().contains("invalid name"), "{bad}: {e}");
        }
        assert!(NameResolver::new("bad-name", "/", vec![]).is_err());
        assert!(NameResolver::new("n", "/ns//x", vec![]).is_err());
        assert_eq!(normalize_namespace("ns/").unwrap(), "/ns");
        assert_eq!(normalize_namespace("").unwrap(), "/");
    }
}
