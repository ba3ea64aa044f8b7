//! Scenario files (the paper's sim1 and corridor, and any file in the same schema): loading and
//! validation. The schema is documented in `scenarios/README.md`.

use crate::input::{self, InputError};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use thiserror::Error;

/// A scenario file larger than this is refused before it is read (the shipped ones are ~2 KB;
/// a 50 MB file cost 1.5 GB of memory in the parser).
pub const MAX_SCENARIO_BYTES: u64 = 4 << 20;
/// Collections in a scenario nest at most this deep (the schema needs 3).
pub const MAX_SCENARIO_NESTING: usize = 32;
/// At most this many entries in each of `obstacles`, `walls`, `wall_circles`.
pub const MAX_SCENARIO_ITEMS: usize = 10_000;
/// `max_time / controller.dt` (the simulated steps of a run) is at most this.
pub const MAX_SCENARIO_STEPS: f64 = 1e6;

/// A scenario file that could not be used.
#[derive(Debug, Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("{path}: {reason}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What the OS said; part of the message, deliberately not an error `source` (an
        /// error-chain printer such as anyhow's `{:#}` would print it twice).
        reason: std::io::Error,
    },
    /// The file was refused before parsing: not a regular file, too large, nested too deep.
    #[error("{path}: {reason}")]
    Input {
        /// The file.
        path: PathBuf,
        /// Which bound it broke (the message names the limit).
        reason: InputError,
    },
    /// The YAML does not fit the schema (missing field, wrong type, unknown field); the message
    /// names the field and the line.
    #[error("{path}: {message}")]
    Schema {
        /// The file.
        path: PathBuf,
        /// The parser's message (names the field).
        message: String,
    },
    /// A value is out of its allowed range.
    #[error("{path}: field `{field}`: {message}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// The dotted field name (`robot.r`, `obstacles[2]`).
        field: String,
        /// What is wrong and the allowed range.
        message: String,
    },
}

/// Robot geometry and wheel limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    /// Wheel radius (m).
    pub r: f64,
    /// Half wheel-base (m).
    pub lx: f64,
    /// Half track (m).
    pub ly: f64,
    /// Footprint radius (m).
    pub radius: f64,
    /// Lower wheel-speed limit (rad/s).
    pub u_min: f64,
    /// Upper wheel-speed limit (rad/s).
    pub u_max: f64,
}

/// NMPC set-up of the scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerSpec {
    /// Sampling time (s).
    pub dt: f64,
    /// Horizon length (steps).
    #[serde(rename = "N")]
    pub n: usize,
    /// State weights (diagonal) for x, y, theta.
    #[serde(rename = "Q")]
    pub q: [f64; 3],
    /// Input weights (diagonal), one per wheel.
    #[serde(rename = "R")]
    pub r: [f64; 4],
    /// Terminal state weights (diagonal).
    #[serde(rename = "P")]
    pub p: [f64; 3],
}

/// Goal tolerance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tolerance {
    /// Position tolerance (m).
    pub xy: f64,
    /// Yaw tolerance (rad).
    pub yaw: f64,
}

/// One scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Scenario name.
    pub name: String,
    /// The robot.
    pub robot: RobotSpec,
    /// The controller.
    pub controller: ControllerSpec,
    /// Horizons the paper ran (informative).
    #[serde(default)]
    pub horizons: Vec<usize>,
    /// Start pose [x (m), y (m), theta (rad)] in the world frame.
    pub start: [f64; 3],
    /// Goal pose [x (m), y (m), theta (rad)] in the world frame.
    pub goal: [f64; 3],
    /// Known circles [x, y, radius] (m).
    #[serde(default)]
    pub obstacles: Vec<[f64; 3]>,
    /// Wall segments [x1, y1, x2, y2] (m), seen only by the lasers.
    #[serde(default)]
    pub walls: Vec<[f64; 4]>,
    /// The walls as circles [x, y, radius] (m), for runs of the controller alone.
    #[serde(default)]
    pub wall_circles: Vec<[f64; 3]>,
    /// Goal tolerance.
    pub tolerance: Tolerance,
    /// Simulated time allowed (s).
    pub max_time: f64,
}

impl Scenario {
    /// Reads and validates a scenario file.
    pub fn load(path: &Path) -> Result<Self, ScenarioError> {
        let text = input::read_text_file(path, MAX_SCENARIO_BYTES).map_err(|reason| match reason {
            InputError::Io(reason) => ScenarioError::Io {
                path: path.to_path_buf(),
                reason,
            },
            reason => ScenarioError::Input {
                path: path.to_path_buf(),
                reason,
            },
        })?;
        Self::parse(&text, path)
    }

    /// Parses and validates scenario text; `path` is used in messages only.
    pub fn parse(text: &str, path: &Path) -> Result<Self, ScenarioError> {
        let refused = |reason| ScenarioError::Input {
            path: path.to_path_buf(),
            reason,
        };
        if text.len() as u64 > MAX_SCENARIO_BYTES {
            return Err(refused(InputError::TooLarge {
                size_bytes: text.len() as u64,
                limit_bytes: MAX_SCENARIO_BYTES,
            }));
        }
        input::check_yaml_depth(text, MAX_SCENARIO_NESTING).map_err(refused)?;
        let s: Scenario = serde_yaml_ng::from_str(text).map_err(|e| ScenarioError::Schema {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        s.validate().map_err(|(field, message)| ScenarioError::Invalid {
            path: path.to_path_buf(),
            field,
            message,
        })?;
        Ok(s)
    }

    /// The known obstacles plus the wall circles: what a controller with no laser is given.
    pub fn all_circles(&self) -> Vec<[f64; 3]> {
        self.obstacles.iter().chain(self.wall_circles.iter()).copied().collect()
    }

    /// Checks every value's range; the error is (dotted field, message with the allowed range).
    pub fn validate(&self) -> Result<(), (String, String)> {
        fn pos(field: &str, v: f64) -> Result<(), (String, String)> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err((field.to_string(), format!("must be finite and > 0 (got {v})")))
            }
        }
        fn nonneg(field: &str, v: f64) -> Result<(), (String, String)> {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err((field.to_string(), format!("must be finite and >= 0 (got {v})")))
            }
        }
        fn finite(field: &str, v: &[f64]) -> Result<(), (String, String)> {
            if v.iter().all(|x| x.is_finite()) {
                Ok(())
            } else {
                Err((field.to_string(), format!("must be finite (got {v:?})")))
            }
        }
        pos("robot.r", self.robot.r)?;
        pos("robot.lx", self.robot.lx)?;
        pos("robot.ly", self.robot.ly)?;
        nonneg("robot.radius", self.robot.radius)?;
        finite("robot.u_min", &[self.robot.u_min])?;
        finite("robot.u_max", &[self.robot.u_max])?;
        if self.robot.u_min >= self.robot.u_max {
            return Err((
                "robot.u_min".into(),
                format!("must be < robot.u_max ({} >= {})", self.robot.u_min, self.robot.u_max),
            ));
        }
        pos("controller.dt", self.controller.dt)?;
        if self.controller.n < 1 {
            return Err(("controller.N".into(), "must be >= 1".into()));
        }
        for (i, q) in self.controller.q.iter().enumerate() {
            nonneg(&format!("controller.Q[{i}]"), *q)?;
        }
        for (i, r) in self.controller.r.iter().enumerate() {
            pos(&format!("controller.R[{i}]"), *r)?;
        }
        for (i, p) in self.controller.p.iter().enumerate() {
            nonneg(&format!("controller.P[{i}]"), *p)?;
        }
        finite("start", &self.start)?;
        finite("goal", &self.goal)?;
        for (name, len) in [
            ("obstacles", self.obstacles.len()),
            ("walls", self.walls.len()),
            ("wall_circles", self.wall_circles.len()),
        ] {
            if len > MAX_SCENARIO_ITEMS {
                return Err((name.into(), format!("{len} entries; at most {MAX_SCENARIO_ITEMS}")));
            }
        }
        for (name, list) in [("obstacles", &self.obstacles), ("wall_circles", &self.wall_circles)] {
            for (i, c) in list.iter().enumerate() {
                finite(&format!("{name}[{i}]"), c)?;
                nonneg(&format!("{name}[{i}].radius"), c[2])?;
            }
        }
        for (i, w) in self.walls.iter().enumerate() {
            finite(&format!("walls[{i}]"), w)?;
        }
        pos("tolerance.xy", self.tolerance.xy)?;
        pos("tolerance.yaw", self.tolerance.yaw)?;
        pos("max_time", self.max_time)?;
        let steps = self.max_time / self.controller.dt;
        if steps > MAX_SCENARIO_STEPS {
            return Err((
                "max_time".into(),
                format!(
                    "max_time / controller.dt = {steps:.3e} simulated steps; at most {MAX_SCENARIO_STEPS:.0e} \
                     (raise controller.dt or lower max_time)"
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shipped(name: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios").join(name)
    }

    #[test]
    fn a_missing_file_names_the_path_and_the_reason_once() {
        let e = Scenario::load(Path::new("/nonexistent/omninav.yaml")).expect_err("no such file");
        let text = e.to_string();
        assert!(text.starts_with("/nonexistent/omninav.yaml: "), "{text}");
        assert!(text.contains("No such file"), "{text}");
        // The reason is in the message, not repeated as a source by error-chain printers.
        assert!(std::error::Error::source(&e).is_none());
    }

    #[test]
    fn unbounded_inputs_are_refused_fast_naming_the_limit() {
        let e = Scenario::load(Path::new("/dev/zero")).expect_err("a device");
        assert!(e.to_string().contains("only regular files are read"), "{e}");
        let deep = format!("name: x\nobstacles: {}", "[".repeat(100_000));
        let e = Scenario::parse(&deep, Path::new("deep.yaml")).expect_err("deep");
        assert!(e.to_string().contains("nesting deeper than the limit of 32"), "{e}");
        let text = std::fs::read_to_string(shipped("paper_sim1.yaml")).expect("read");
        let tiny_dt = text.replace("dt: 0.2", "dt: 0.000001");
        assert_ne!(tiny_dt, text, "the shipped sim1 sets dt: 0.2");
        let e = Scenario::parse(&tiny_dt, Path::new("s.yaml")).expect_err("1e8 steps");
        assert!(
            e.to_string().contains("field `max_time`") && e.to_string().contains("at most 1e6"),
            "{e}"
        );
    }

    #[test]
    fn shipped_scenarios_load() {
        let s = Scenario::load(&shipped("paper_sim1.yaml")).expect("sim1 loads");
        assert_eq!(s.controller.n, 20);
        assert_eq!(s.obstacles.len(), 1);
        let c = Scenario::load(&shipped("paper_corridor.yaml")).expect("corridor loads");
        assert_eq!(c.all_circles().len(), 49);
    }

    #[test]
    fn missing_field_is_named() {
        let text = std::fs::read_to_string(shipped("paper_sim1.yaml")).expect("read");
        let without_goal: String = text
            .lines()
            .filter(|l| !l.starts_with("goal:"))
            .collect::<Vec<_>>()
            .join("\n");
        let err = Scenario::parse(&without_goal, Path::new("x.yaml")).expect_err("must fail");
        assert!(err.to_string().contains("goal"), "{err}");
    }

    #[test]
    fn bad_range_is_named() {
        let text = std::fs::read_to_string(shipped("paper_sim1.yaml")).expect("read");
        let bad = text.replace("dt: 0.2", "dt: -0.2");
        let err = Scenario::parse(&bad, Path::new("x.yaml")).expect_err("must fail");
        assert!(err.to_string().contains("controller.dt"), "{err}");
    }
}
