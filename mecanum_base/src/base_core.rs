//! Base controller core (no ROS): a velocity command -> inverse kinematics -> direction-preserving
//! saturation -> the four wheel speeds, with a watchdog that commands zero when the last command
//! is older than a timeout, and rejection (with the reason) of NaN or infinite commands.

use crate::kinematics::{saturate_uniform, BodyTwist, MecanumGeometry, WheelSpeeds};
use thiserror::Error;

/// Settings of the base controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseSettings {
    /// Base geometry.
    pub geometry: MecanumGeometry,
    /// Wheel-speed limit (rad/s), > 0; larger commands are scaled down uniformly.
    pub max_wheel_speed_rad_s: f64,
    /// A command older than this (s) is replaced by zero; > 0.
    pub cmd_timeout_s: f64,
}

impl Default for BaseSettings {
    fn default() -> Self {
        Self {
            geometry: MecanumGeometry::PAPER,
            max_wheel_speed_rad_s: 4.0,
            cmd_timeout_s: 0.5,
        }
    }
}

impl BaseSettings {
    /// Checks every field; the error names it and the allowed range.
    pub fn validate(&self) -> Result<(), BaseError> {
        self.geometry.validate().map_err(|e| BaseError::Invalid {
            field: "geometry",
            message: e.to_string(),
        })?;
        if !(self.max_wheel_speed_rad_s.is_finite() && self.max_wheel_speed_rad_s > 0.0) {
            return Err(BaseError::Invalid {
                field: "max_wheel_speed_rad_s",
                message: format!("must be finite and > 0 (got {})", self.max_wheel_speed_rad_s),
            });
        }
        if !(self.cmd_timeout_s.is_finite() && self.cmd_timeout_s > 0.0) {
            return Err(BaseError::Invalid {
                field: "cmd_timeout_s",
                message: format!("must be finite and > 0 (got {})", self.cmd_timeout_s),
            });
        }
        Ok(())
    }
}

/// Errors of the base controller core.
#[derive(Debug, Error, PartialEq)]
pub enum BaseError {
    /// A setting out of range.
    #[error("base setting `{field}`: {message}")]
    Invalid {
        /// The field.
        field: &'static str,
        /// What is wrong, with the allowed range.
        message: String,
    },
    /// A command with a NaN or infinite component: it was not used.
    #[error("cmd_vel rejected: {field} is {value} (must be finite)")]
    NonFinite {
        /// The Twist field (`linear.x`, ..., `angular.z`).
        field: &'static str,
        /// The value received.
        value: f64,
    },
    /// A time stamp that is not finite.
    #[error("cmd_vel rejected: receive time {0} is not finite")]
    BadTime(f64),
}

/// Why the wheel command is what it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CommandState {
    /// No command has been received yet: zero.
    NoCommand,
    /// Following the last command.
    Following,
    /// The last command is older than the timeout: zero.
    TimedOut,
}

/// The wheel speeds to publish.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelCommand {
    /// Wheel speeds (rad/s), FL FR RL RR.
    pub speeds_rad_s: WheelSpeeds,
    /// The uniform scale applied by the saturation (1 = none; 0 when zeroed).
    pub scale: f64,
    /// Why.
    pub state: CommandState,
}

/// Checks all six fields of a geometry_msgs/Twist and keeps the planar part.
pub fn planar_twist(linear: [f64; 3], angular: [f64; 3]) -> Result<BodyTwist, BaseError> {
    const NAMES: [&str; 6] = [
        "linear.x",
        "linear.y",
        "linear.z",
        "angular.x",
        "angular.y",
        "angular.z",
    ];
    for (i, v) in linear.iter().chain(angular.iter()).enumerate() {
        if !v.is_finite() {
            return Err(BaseError::NonFinite {
                field: NAMES[i],
                value: *v,
            });
        }
    }
    Ok(BodyTwist {
        vx_m_s: linear[0],
        vy_m_s: linear[1],
        wz_rad_s: angular[2],
    })
}

/// The base controller: last command and its receive time.
#[derive(Debug, Clone)]
pub struct BaseCore {
    settings: BaseSettings,
    last: Option<(BodyTwist, f64)>,
}

impl BaseCore {
    /// A controller with validated settings.
    pub fn new(settings: BaseSettings) -> Result<Self, BaseError> {
        settings.validate()?;
        Ok(Self { settings, last: None })
    }

    /// The settings.
    pub fn settings(&self) -> &BaseSettings {
        &self.settings
    }

    /// Replaces the settings (a parameter set); on error the old ones stay.
    pub fn set_settings(&mut self, settings: BaseSettings) -> Result<(), BaseError> {
        settings.validate()?;
        self.settings = settings;
        Ok(())
    }

    /// Takes a command received at `now_s` (any monotonic clock, s). A non-finite one is
    /// rejected and the previous command stays in force (the watchdog still runs on it).
    pub fn on_cmd(&mut self, twist: BodyTwist, now_s: f64) -> Result<(), BaseError> {
        if !now_s.is_finite() {
            return Err(BaseError::BadTime(now_s));
        }
        planar_twist([twist.vx_m_s, twist.vy_m_s, 0.0], [0.0, 0.0, twist.wz_rad_s])?;
        self.last = Some((twist, now_s));
        Ok(())
    }

    /// The wheel command at `now_s`: zero when there is no command or it is older than the
    /// timeout (also when the clock went backwards by more than the timeout, e.g. a sim reset).
    pub fn wheel_command(&self, now_s: f64) -> WheelCommand {
        let zero = |state| WheelCommand {
            speeds_rad_s: [0.0; 4],
            scale: 0.0,
            state,
        };
        match self.last {
            None => zero(CommandState::NoCommand),
            Some((twist, t)) => {
                let age = now_s - t;
                if age.is_nan() || age.abs() > self.settings.cmd_timeout_s {
                    return zero(CommandState::TimedOut);
                }
                let (speeds, scale) = saturate_uniform(
                    self.settings.geometry.inverse(twist),
                    self.settings.max_wheel_speed_rad_s,
                );
                WheelCommand {
                    speeds_rad_s: speeds,
                    scale,
                    state: CommandState::Following,
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn core() -> BaseCore {
        BaseCore::new(BaseSettings::default()).expect("valid")
    }

    #[test]
    fn follows_command_with_inverse_kinematics() {
        let mut c = core();
        let v = BodyTwist {
            vx_m_s: 0.1,
            vy_m_s: 0.05,
            wz_rad_s: 0.2,
        };
        c.on_cmd(v, 10.0).expect("finite");
        let w = c.wheel_command(10.1);
        assert_eq!(w.state, CommandState::Following);
        assert_eq!(w.scale, 1.0);
        assert_eq!(w.speeds_rad_s, c.settings().geometry.inverse(v));
        let back = c.settings().geometry.forward(&w.speeds_rad_s);
        assert!((back.vx_m_s - 0.1).abs() < 1e-12 && (back.wz_rad_s - 0.2).abs() < 1e-12);
    }

    #[test]
    fn saturation_keeps_direction() {
        let mut c = core();
        let v = BodyTwist {
            vx_m_s: 1.0,
            vy_m_s: 0.5,
            wz_rad_s: 0.0,
        };
        c.on_cmd(v, 0.0).expect("finite");
        let w = c.wheel_command(0.0);
        assert!(w.scale < 1.0);
        assert!(w.speeds_rad_s.iter().all(|x| x.abs() <= 4.0 + 1e-12));
        let back = c.settings().geometry.forward(&w.speeds_rad_s);
        assert!((back.vy_m_s / back.vx_m_s - 0.5).abs() < 1e-12);
    }

    #[test]
    fn watchdog_zeroes_old_commands() {
        let mut c = core();
        assert_eq!(c.wheel_command(0.0).state, CommandState::NoCommand);
        c.on_cmd(
            BodyTwist {
                vx_m_s: 0.1,
                ..Default::default()
            },
            1.0,
        )
        .expect("finite");
        assert_eq!(c.wheel_command(1.5).state, CommandState::Following);
        let w = c.wheel_command(1.51);
        assert_eq!(w.state, CommandState::TimedOut);
        assert_eq!(w.speeds_rad_s, [0.0; 4]);
        assert_eq!(c.wheel_command(0.0).state, CommandState::TimedOut, "clock went back");
    }

    #[test]
    fn non_finite_is_rejected_with_the_field_and_old_kept() {
        let mut c = core();
        let good = BodyTwist {
            vx_m_s: 0.1,
            ..Default::default()
        };
        c.on_cmd(good, 0.0).expect("finite");
        let e = c
            .on_cmd(
                BodyTwist {
                    wz_rad_s: f64::NAN,
                    ..good
                },
                0.1,
            )
            .expect_err("nan");
        assert!(e.to_string().contains("angular.z"), "{e}");
        assert_eq!(
            planar_twist([0.0, 0.0, f64::INFINITY], [0.0; 3]),
            Err(BaseError::NonFinite {
                field: "linear.z",
                value: f64::INFINITY
            })
        );
        // the old command is still in force, and still times out from its own stamp
        assert_eq!(c.wheel_command(0.2).speeds_rad_s, c.settings().geometry.inverse(good));
        assert_eq!(c.wheel_command(0.6).state, CommandState::TimedOut);
    }

    #[test]
    fn bad_settings_name_the_field_and_keep_old() {
        let mut c = core();
        let mut s = *c.settings();
        s.cmd_timeout_s = 0.0;
        let e = c.set_settings(s).expect_err("bad");
        assert!(e.to_string().contains("cmd_timeout_s"));
        assert_eq!(c.settings().cmd_timeout_s, 0.5);
    }
}
