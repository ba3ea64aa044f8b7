//! Node configuration from a command line and environment: domain id, loopback binding, node
//! name/namespace rules, parameter precedence across `--params-file` (Nav2 layout, namespaced and
//! wildcard sections) and `-p`, and the errors that name what is wrong.

use params::{NodeParams, ParamError, ParamSpec, ParamValue};

use ros_node::{NodeConfig, NodeRuntime, RuntimeError};
use std::collections::HashMap;

fn cfg(args: &[&str], env: &[(&str, &str)]) -> Result<(NodeConfig, Vec<String>), RuntimeError> {
    let env: HashMap<String, String> = env.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect();
    NodeConfig::from_args_env("base_controller", args.iter().map(|s| s.to_string()), move |k| {
        env.get(k).cloned()
    })
}

#[test]
fn environment_sets_domain_and_loopback() {
    let (c, _) = cfg(&[], &[]).unwrap();
    assert_eq!((c.domain_id, c.localhost_only), (0, false));
    let (c, _) = cfg(
        &[],
        &[("ROS_DOMAIN_ID", "42"), ("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")],
    )
    .unwrap();
    assert_eq!((c.domain_id, c.localhost_only), (42, true));
    let (c, _) = cfg(&[], &[("ROS_LOCALHOST_ONLY", "1")]).unwrap();
    assert!(c.localhost_only);
    let (c, _) = cfg(
        &[],
        &[("ROS_LOCALHOST_ONLY", "1"), ("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET")],
    )
    .unwrap();
    assert!(c.localhost_only, "ROS_LOCALHOST_ONLY=1 still binds to loopback");
    let e = cfg(&[], &[("ROS_DOMAIN_ID", "300")]).unwrap_err().to_string();
    assert!(e.contains("ROS_DOMAIN_ID") && e.contains("[0, 232]"), "{e}");
    let e = cfg(&[], &[("ROS_AUTOMATIC_DISCOVERY_RANGE", "everywhere")])
        .unwrap_err()
        .to_string();
    assert!(e.contains("ROS_AUTOMATIC_DISCOVERY_RANGE"), "{e}");
}

#[test]
fn ros_args_set_name_namespace_remaps_and_log_level() {
    let (c, user) = cfg(
        &[
            "scenario.yaml",
            "--ros-args",
            "-r",
            "__node:=base2",
            "-r",
            "__ns:=/r1",
            "-r",
            "cmd_vel:=nav_vel",
            "--log-level",
            "warn",
        ],
        &[],
    )
    .unwrap();
    assert_eq!(user, ["scenario.yaml"]);
    assert_eq!((c.name.as_str(), c.namespace.as_str()), ("base2", "/r1"));
    assert_eq!(c.remaps.len(), 1);
    assert_eq!(c.log_level, Some(params::LogLevel::Warn));
    let e = cfg(&["--ros-args", "--remapp", "a:=b"], &[]).unwrap_err().to_string();
    assert!(e.contains("`--remapp`"), "{e}");
}

#[derive(Debug, Clone, PartialEq)]
struct P {
    rate_hz: f64,
    frame: String,
    gains: Vec<f64>,
    watchdog_s: f64,
}

impl Default for P {
    fn default() -> Self {
        P {
            rate_hz: 50.0,
            frame: "base_link".into(),
            gains: vec![1.0],
            watchdog_s: 0.5,
        }
    }
}

impl NodeParams for P {
    fn specs() -> Vec<ParamSpec<Self>> {
        vec![
            Self::param("rate_hz", "rate (Hz)", |p| &p.rate_hz, |p| &mut p.rate_hz).range(1.0, 500.0),
            Self::param("frame", "frame", |p| &p.frame, |p| &mut p.frame),
            Self::param("gains", "gains", |p| &p.gains, |p| &mut p.gains).range(0.0, 5.0),
            Self::param(
                "watchdog.timeout_s",
                "cmd_vel timeout (s)",
                |p| &p.watchdog_s,
                |p| &mut p.watchdog_s,
            )
            .range(0.01, 10.0),
        ]
    }
    fn validate(&self) -> Result<(), ParamError> {
        Ok(())
    }
}

#[test]
fn params_files_and_p_values_apply_in_order_with_nav2_sections() {
    let dir = std::env::temp_dir().join(format!("omninav-params-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("nav.yaml");
    std::fs::write(
        &file,
        "/**:\n  ros__parameters:\n    use_sim_time: true\n    frame: from_wildcard\n\
         r1:\n  base_controller:\n    ros__parameters:\n      rate_hz: 20\n      watchdog:\n        timeout_s: 0.2\n\
         base_controller:\n  ros__parameters:\n    rate_hz: 99.0\n\
         /r1/other_node:\n  ros__parameters:\n    bogus: 1\n",
    )
    .unwrap();
    let f = file.to_str().unwrap();
    let (c, _) = cfg(
        &[
            "--ros-args",
            "-r",
            "__ns:=/r1",
            "-p",
            "gains:=[1, 2.5]",
            "--params-file",
            f,
            "-p",
            "rate_hz:=30.0",
        ],
        &[],
    )
    .unwrap();
    let o = c.collect_overrides().unwrap();
    let names: Vec<(&str, &ParamValue)> = o.iter().map(|(n, v, _)| (n.as_str(), v)).collect();
    assert_eq!(
        names,
        [
            ("gains", &ParamValue::DoubleArray(vec![1.0, 2.5])),
            ("use_sim_time", &ParamValue::Boolean(true)),
            ("frame", &ParamValue::String("from_wildcard".into())),
            ("rate_hz", &ParamValue::Integer(20)),
            ("watchdog.timeout_s", &ParamValue::Double(0.2)),
            ("rate_hz", &ParamValue::Double(30.0)),
        ],
        "the root-namespace `base_controller:` and `/r1/other_node` sections do not apply to /r1/base_controller"
    );
    assert!(
        o[3].2.contains("nav.yaml") && o[3].2.contains("/r1/base_controller"),
        "origin names file and section: {}",
        o[3].2
    );

    // Started: overrides are applied in order, validated, use_sim_time switches the clock.
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let mut c = c.clone();
        c.domain_id = 14;
        c.localhost_only = true;
        let (node, p) = NodeRuntime::new::<P>(c).unwrap();
        assert_eq!(
            p.get(),
            P {
                rate_hz: 30.0,
                frame: "from_wildcard".into(),
                gains: vec![1.0, 2.5],
                watchdog_s: 0.2
            }
        );
        assert!(node.clock().is_sim());
        assert_eq!(node.fully_qualified_name(), "/r1/base_controller");
        assert_eq!(node.resolve("cmd_vel").unwrap(), "/r1/cmd_vel");
        assert_eq!(node.resolve("~/status").unwrap(), "/r1/base_controller/status");
    });

    // A bad value in the file names the key, the range and the file.
    std::fs::write(&file, "/**:\n  ros__parameters:\n    gains: [1.0, 7.0]\n").unwrap();
    let (mut c, _) = cfg(&["--ros-args", "--params-file", f], &[]).unwrap();
    c.domain_id = 14;
    c.localhost_only = true;
    let e = rt.block_on(async { NodeRuntime::new::<P>(c).unwrap_err().to_string() });
    assert!(
        e.ends_with("nav.yaml (section `/**`): parameter `gains` = 7 is out of range [0, 5]"),
        "{e}"
    );
    // An unknown key names the key and where it came from.
    std::fs::write(&file, "base_controller:\n  ros__parameters:\n    rate: 3.0\n").unwrap();
    let (mut c, _) = cfg(&["--ros-args", "--params-file", f], &[]).unwrap();
    c.domain_id = 14;
    c.localhost_only = true;
    let e = rt.block_on(async { NodeRuntime::new::<P>(c).unwrap_err().to_string() });
    assert!(e.contains("unknown parameter `rate`") && e.contains("nav.yaml"), "{e}");
    // A missing file names it.
    let (c, _) = cfg(&["--ros-args", "--params-file", "/nonexistent/x.yaml"], &[]).unwrap();
    assert!(c
        .collect_overrides()
        .unwrap_err()
        .to_string()
        .contains("/nonexistent/x.yaml"));
    std::fs::remove_dir_all(&dir).ok();
}
