//! Reading action-leaf inputs into goal fields with the leaf's error code on bad input: a number
//! that must be finite, a number of seconds that becomes a `builtin_interfaces/Duration`, the
//! common inputs of the straight-line behaviors.

use bt_runtime::{TickContext, TickError};
use interfaces::builtin_interfaces::Duration;
use interfaces::geometry_msgs::Point;

use crate::action_node::LeafError;

/// Longest duration a `builtin_interfaces/Duration` holds (s).
pub const MAX_DURATION_S: f64 = i32::MAX as f64;

/// Maps a port error to a [`LeafError`] with `code`.
pub fn port_error(code: u16) -> impl Fn(TickError) -> LeafError {
    move |e| LeafError {
        code,
        msg: e.to_string(),
    }
}

/// Input `port` as a finite number (`default` when unset); else a [`LeafError`] with `code`.
pub fn finite_input(ctx: &TickContext<'_>, port: &str, default: f64, code: u16) -> Result<f64, LeafError> {
    let v = ctx.try_input::<f64>(port).map_err(port_error(code))?.unwrap_or(default);
    if v.is_finite() {
        Ok(v)
    } else {
        Err(LeafError {
            code,
            msg: format!("{}: port `{port}` must be a finite number, got {v}", ctx.path()),
        })
    }
}

/// Input `port` in seconds (`default` when unset), within ±[`MAX_DURATION_S`], as a Duration.
pub fn duration_input(ctx: &TickContext<'_>, port: &str, default: f64, code: u16) -> Result<Duration, LeafError> {
    seconds_to_duration(ctx, port, finite_input(ctx, port, default, code)?, code)
}

/// `s` seconds read from `port` as a Duration, within ±[`MAX_DURATION_S`].
pub fn seconds_to_duration(ctx: &TickContext<'_>, port: &str, s: f64, code: u16) -> Result<Duration, LeafError> {
    if s.abs() > MAX_DURATION_S {
        return Err(LeafError {
            code,
            msg: format!(
                "{}: port `{port}` = {s} s is out of range (at most {MAX_DURATION_S} s)",
                ctx.path()
            ),
        });
    }
    Ok(Duration::from_secs_f64(s))
}

/// The inputs of Nav2's straight-line behaviors (`BackUp`, `DriveOnHeading`): a distance port
/// and a speed port (Nav2's defaults 0.15 m, 0.025 m/s), `time_allowance` (10 s) and
/// `disable_collision_checks` (false). The goal's `target` is `(distance, 0, 0)`, as Nav2's leaves send.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearMotion {
    /// `(distance, 0, 0)` (m).
    pub target: Point,
    /// Speed (m/s).
    pub speed: f32,
    /// Time allowed.
    pub time_allowance: Duration,
    /// Skip the collision checks.
    pub disable_collision_checks: bool,
}

/// Reads [`LinearMotion`] from `dist_port` and `speed_port`; bad input fails with `code`.
pub fn linear_motion(
    ctx: &TickContext<'_>,
    dist_port: &str,
    speed_port: &str,
    code: u16,
) -> Result<LinearMotion, LeafError> {
    Ok(LinearMotion {
        target: Point {
            x: finite_input(ctx, dist_port, 0.15, code)?,
            y: 0.0,
            z: 0.0,
        },
        speed: finite_input(ctx, speed_port, 0.025, code)? as f32,
        time_allowance: duration_input(ctx, "time_allowance", 10.0, code)?,
        disable_collision_checks: ctx
            .try_input::<bool>("disable_collision_checks")
            .map_err(port_error(code))?
            .unwrap_or(false),
    })
}

/// A result's `error_code` / `error_msg` as a [`LeafError`] (what every Nav2 leaf's `on_aborted` writes).
pub fn result_error(code: u16, msg: &str) -> LeafError {
    LeafError {
        code,
        msg: msg.to_string(),
    }
}
