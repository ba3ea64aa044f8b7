//! `omninav_bringup/params/omninav.yaml`, the stack's default parameter file, read through the
//! `params` crate's own params-file parser for each node exactly as the node does at start-up
//! (`--params-file`, in the root namespace and under `-r __ns:=/robot1`): every key must be a
//! parameter of that node, every value valid, every declared parameter present (as a key or as a
//! documented `# name: value` line left at its default), and every parameter documented.

use std::path::{Path, PathBuf};

use behavior_trees::NavigatorParams;
use mecanum_base::node::{BaseControllerParams, MecanumSimParams};
use nmpc_controller::node::NmpcNodeParams;
use obstacle_layer::node::ObstacleLayerParams;
use params::{NodeParams, ParamError, Params};
use ros_node::NodeConfig;

fn bringup_file() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("omninav_bringup/params/omninav.yaml")
}

/// The nodes the file configures: (node name, declared parameter names, loader).
type Loader = fn(&NodeConfig) -> Result<(), String>;

fn load<P: NodeParams>(cfg: &NodeConfig) -> Result<(), String> {
    let overrides = cfg.collect_overrides().map_err(|e| e.to_string())?;
    Params::<P>::with_overrides(&overrides)
        .map(|_| ())
        .map_err(|e: ParamError| e.to_string())
}

fn names<P: NodeParams>() -> Vec<&'static str> {
    P::specs().iter().map(|s| s.name).collect()
}

fn nodes() -> Vec<(&'static str, Vec<&'static str>, Loader)> {
    vec![
        (
            "base_controller",
            names::<BaseControllerParams>(),
            load::<BaseControllerParams>,
        ),
        ("mecanum_sim", names::<MecanumSimParams>(), load::<MecanumSimParams>),
        (
            "obstacle_layer",
            names::<ObstacleLayerParams>(),
            load::<ObstacleLayerParams>,
        ),
        ("nmpc_controller", names::<NmpcNodeParams>(), load::<NmpcNodeParams>),
        ("bt_navigator", names::<NavigatorParams>(), load::<NavigatorParams>),
    ]
}

/// The file's text split into node sections: (header key, lines of the section).
fn sections(text: &str) -> Vec<(String, Vec<String>)> {
    let mut out: Vec<(String, Vec<String>)> = Vec::new();
    for line in text.lines() {
        if !line.starts_with([' ', '#']) && line.trim_end().ends_with(':') {
            out.push((line.trim_end().trim_end_matches(':').to_string(), Vec::new()));
        } else if let Some((_, body)) = out.last_mut() {
            body.push(line.to_string());
        }
    }
    out
}

/// `name` of a `    name: value` line (uncommented = true) or a `    # name: value` line.
fn key_of(line: &str) -> Option<(String, bool)> {
    let t = line.trim_start();
    let (t, set) = match t.strip_prefix("# ") {
        Some(rest) => (rest, false),
        None => (t, true),
    };
    let (k, _) = t.split_once(": ")?;
    let ok = !k.is_empty() && k.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '.');
    ok.then(|| (k.to_string(), set))
}

#[test]
fn every_section_is_one_of_our_nodes_and_loads_in_any_namespace() {
    let path = bringup_file();
    let text = std::fs::read_to_string(&path).expect("read omninav.yaml");
    let known: Vec<&str> = nodes().iter().map(|n| n.0).collect();
    for (header, _) in sections(&text) {
        let node = header
            .strip_prefix("/**/")
            .unwrap_or_else(|| panic!("section `{header}`: expected `/**/<node>` so it applies in every namespace"));
        assert!(
            known.contains(&node),
            "section `{header}` is for no node of ours ({known:?})"
        );
    }
    for ns in ["/", "/robot1", "/fleet/robot7"] {
        for (name, _, loader) in nodes() {
            let cfg = NodeConfig::new(name, 0).namespace(ns).params_file(&path);
            let overrides = cfg.collect_overrides().expect("parse the file");
            assert!(
                overrides.len() > 1,
                "{name} in {ns}: no section of {} applies",
                path.display()
            );
            loader(&cfg).unwrap_or_else(|e| panic!("{name} in {ns}: {e}"));
        }
    }
}

#[test]
fn every_parameter_is_listed_and_documented() {
    let text = std::fs::read_to_string(bringup_file()).expect("read omninav.yaml");
    let secs = sections(&text);
    for (name, declared, _) in nodes() {
        let (_, body) = secs
            .iter()
            .find(|(h, _)| h == &format!("/**/{name}"))
            .unwrap_or_else(|| panic!("no `/**/{name}` section"));
        let mut seen = Vec::new();
        for (i, line) in body.iter().enumerate() {
            let Some((key, set)) = key_of(line) else { continue };
            let param = key != "ros__parameters" && (set || declared.contains(&key.as_str()));
            if !param {
                continue;
            }
            if set {
                assert!(
                    declared.contains(&key.as_str()) || key == "use_sim_time",
                    "{name}: `{key}` is not a parameter of this node"
                );
            }
            // The line above is a comment that is not itself a parameter line (documentation).
            let doc = body[..i]
                .iter()
                .rev()
                .take_while(|l| l.trim_start().starts_with('#'))
                .any(|l| key_of(l).is_none_or(|(k, _)| !declared.contains(&k.as_str())));
            assert!(doc, "{name}: `{key}` has no comment giving its unit and meaning");
            seen.push(key);
        }
        for d in declared.iter().chain(["use_sim_time"].iter()) {
            assert!(
                seen.iter().any(|s| s == d),
                "{name}: parameter `{d}` is missing from omninav.yaml"
            );
        }
    }
}

#[test]
fn the_commented_defaults_are_valid_values_too() {
    // Uncomment every `# name: value` line naming a declared parameter and load again.
    let text = std::fs::read_to_string(bringup_file()).expect("read omninav.yaml");
    let all: Vec<&str> = nodes().iter().flat_map(|n| n.1.clone()).collect();
    let uncommented: String = text
        .lines()
        .map(|l| match key_of(l) {
            Some((k, false)) if l.starts_with("    #") && all.contains(&k.as_str()) => l.replacen("# ", "", 1),
            _ => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert_ne!(uncommented, text, "no commented defaults found");
    // The tree paths name the install prefix; here the shipped trees stand in for it.
    let trees = behavior_trees::trees_dir().display().to_string();
    let uncommented = uncommented.replace("<prefix>/share/behavior_trees/trees", &trees);
    let dir = std::env::temp_dir().join(format!("bringup_params_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp dir");
    let path = dir.join("omninav_all.yaml");
    std::fs::write(&path, &uncommented).expect("write");
    for (name, _, loader) in nodes() {
        let cfg = NodeConfig::new(name, 0).namespace("/robot1").params_file(&path);
        loader(&cfg).unwrap_or_else(|e| panic!("{name} with the commented values set: {e}"));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_typo_or_bad_value_in_the_file_is_refused_naming_the_key() {
    // The checks above can fail: the same loader refuses an unknown key and an out-of-range value.
    let text = std::fs::read_to_string(bringup_file()).expect("read omninav.yaml");
    let dir = std::env::temp_dir().join(format!("bringup_params_bad_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp dir");
    for (from, to, key) in [
        ("    cmd_timeout_s: 0.5", "    cmd_timeout: 0.5", "cmd_timeout"),
        ("    cmd_timeout_s: 0.5", "    cmd_timeout_s: -1.0", "cmd_timeout_s"),
    ] {
        assert!(text.contains(from));
        let path = dir.join("bad.yaml");
        std::fs::write(&path, text.replacen(from, to, 1)).expect("write");
        let cfg = NodeConfig::new("base_controller", 0).params_file(&path);
        let err = load::<BaseControllerParams>(&cfg).expect_err("refused");
        assert!(err.contains(key), "{err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
