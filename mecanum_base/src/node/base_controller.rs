//! The `base_controller` node: `cmd_vel` (geometry_msgs/Twist, or TwistStamped with
//! `enable_stamped_cmd_vel`) ->
//! [`BaseCore`] -> `wheel_commands` (sensor_msgs/JointState velocities, rad/s) at a fixed rate,
//! and at once on every accepted command; watchdog to zero; NaN/inf commands logged and
//! dropped.

use super::{check_joint_names, NodeError, Throttle};
use crate::base_core::{BaseCore, BaseSettings, CommandState};
use crate::kinematics::{BodyTwist, MecanumGeometry};
use futures::StreamExt;
use interfaces::geometry_msgs::Twist;
use interfaces::sensor_msgs::JointState;
use interfaces::std_msgs::Header;
use params::{NodeParams, ParamError, ParamSpec, Params};
use ros_node::{qos, CmdVelSubscription, Node, NodeRuntime};
use std::time::Duration;

/// Parameters of `base_controller` (names as `ros2 param list` shows them).
#[derive(Debug, Clone, PartialEq)]
pub struct BaseControllerParams {
    /// `wheel_radius_m`: wheel radius r (m), [0.001, 10], default 0.1.
    pub wheel_radius_m: f64,
    /// `half_wheelbase_m`: lx (m), [0.001, 10], default 0.3.
    pub half_wheelbase_m: f64,
    /// `half_track_m`: ly (m), [0.001, 10], default 0.2.
    pub half_track_m: f64,
    /// `max_wheel_speed_rad_s`: uniform saturation limit (rad/s), [0.001, 1000], default 4.0.
    pub max_wheel_speed_rad_s: f64,
    /// `cmd_timeout_s`: watchdog (s), [0.01, 60], default 0.5.
    pub cmd_timeout_s: f64,
    /// `publish_rate_hz`: fixed publish rate (Hz), [1, 1000], default 50.
    pub publish_rate_hz: f64,
    /// `publish_on_command`: also publish at once on each accepted cmd_vel, default true.
    pub publish_on_command: bool,
    /// `enable_stamped_cmd_vel` (Nav2's name; formerly `use_stamped`): subscribe
    /// geometry_msgs/TwistStamped instead of Twist (read-only), default false.
    pub enable_stamped_cmd_vel: bool,
    /// `joint_names`: the four wheel joints FL, FR, RL, RR.
    pub joint_names: Vec<String>,
    /// `frame_id`: header frame of the JointState, default `base_link`.
    pub frame_id: String,
}

impl Default for BaseControllerParams {
    fn default() -> Self {
        Self {
            wheel_radius_m: MecanumGeometry::PAPER.wheel_radius_m,
            half_wheelbase_m: MecanumGeometry::PAPER.half_wheelbase_m,
            half_track_m: MecanumGeometry::PAPER.half_track_m,
            max_wheel_speed_rad_s: 4.0,
            cmd_timeout_s: 0.5,
            publish_rate_hz: 50.0,
            publish_on_command: true,
            enable_stamped_cmd_vel: false,
            joint_names: super::default_joint_names(),
            frame_id: "base_link".into(),
        }
    }
}

impl NodeParams for BaseControllerParams {
    fn specs() -> Vec<ParamSpec<Self>> {
        vec![
            Self::param(
                "wheel_radius_m",
                "wheel radius r (m)",
                |p| &p.wheel_radius_m,
                |p| &mut p.wheel_radius_m,
            )
            .range(0.001, 10.0),
            Self::param(
                "half_wheelbase_m",
                "half wheel-base lx: centre to wheel axles along x (m)",
                |p| &p.half_wheelbase_m,
                |p| &mut p.half_wheelbase_m,
            )
            .range(0.001, 10.0),
            Self::param(
                "half_track_m",
                "half track ly: centre to wheel planes along y (m)",
                |p| &p.half_track_m,
                |p| &mut p.half_track_m,
            )
            .range(0.001, 10.0),
            Self::param(
                "max_wheel_speed_rad_s",
                "wheel-speed limit; larger commands are scaled down uniformly (rad/s)",
                |p| &p.max_wheel_speed_rad_s,
                |p| &mut p.max_wheel_speed_rad_s,
            )
            .range(0.001, 1000.0),
            Self::param(
                "cmd_timeout_s",
                "command zero wheel speeds when cmd_vel is older than this (s)",
                |p| &p.cmd_timeout_s,
                |p| &mut p.cmd_timeout_s,
            )
            .range(0.01, 60.0),
            Self::param(
                "publish_rate_hz",
                "fixed rate of wheel_commands (Hz)",
                |p| &p.publish_rate_hz,
                |p| &mut p.publish_rate_hz,
            )
            .range(1.0, 1000.0),
            Self::param(
                "publish_on_command",
                "also publish at once on every accepted cmd_vel",
                |p| &p.publish_on_command,
                |p| &mut p.publish_on_command,
            ),
            Self::param(
                "enable_stamped_cmd_vel",
                "cmd_vel is geometry_msgs/TwistStamped instead of Twist (Nav2's name; set alike on every node)",
                |p| &p.enable_stamped_cmd_vel,
                |p| &mut p.enable_stamped_cmd_vel,
            )
            .read_only(),
            Self::param(
                "joint_names",
                "wheel joint names in the order FL, FR, RL, RR",
                |p| &p.joint_names,
                |p| &mut p.joint_names,
            ),
            Self::param(
                "frame_id",
                "header frame of wheel_commands",
                |p| &p.frame_id,
                |p| &mut p.frame_id,
            ),
        ]
    }

    fn renamed() -> &'static [(&'static str, &'static str)] {
        // One name for the switch on every node (Nav2's); the old name is refused with the new
        // one rather than aliased, so a file cannot set the two differently.
        &[("use_stamped", "enable_stamped_cmd_vel")]
    }

    fn validate(&self) -> Result<(), ParamError> {
        check_joint_names("joint_names", &self.joint_names)
    }
}

impl BaseControllerParams {
    /// The core's settings.
    pub fn settings(&self) -> BaseSettings {
        BaseSettings {
            geometry: MecanumGeometry {
                wheel_radius_m: self.wheel_radius_m,
                half_wheelbase_m: self.half_wheelbase_m,
                half_track_m: self.half_track_m,
            },
            max_wheel_speed_rad_s: self.max_wheel_speed_rad_s,
            cmd_timeout_s: self.cmd_timeout_s,
        }
    }
}

fn twist_parts(t: &Twist) -> ([f64; 3], [f64; 3]) {
    (
        [t.linear.x, t.linear.y, t.linear.z],
        [t.angular.x, t.angular.y, t.angular.z],
    )
}

/// The `base_controller` node: its core (the command, the watchdog) outlives one participant.
#[derive(Debug)]
pub struct BaseController {
    core: BaseCore,
}

impl Node for BaseController {
    const NAME: &'static str = "base_controller";
    const INTERFACES: &'static str =
        "sub  cmd_vel         geometry_msgs/Twist (or TwistStamped: enable_stamped_cmd_vel), reliable 10
        pub  wheel_commands  sensor_msgs/JointState (wheel velocities rad/s), reliable 10";
    type Params = BaseControllerParams;
    type Error = NodeError;

    fn configure(params: &Params<BaseControllerParams>) -> Result<Self, NodeError> {
        let core = BaseCore::new(params.get().settings()).map_err(|e| NodeError::Settings(e.to_string()))?;
        Ok(BaseController { core })
    }

    fn run(
        &mut self,
        rt: NodeRuntime,
        params: Params<BaseControllerParams>,
    ) -> impl std::future::Future<Output = Result<(), NodeError>> + Send + '_ {
        run_base_controller(&mut self.core, rt, params)
    }
}

/// Runs `base_controller` on `rt` until `rt.shutdown()` fires.
///
/// Topics (relative, so namespaces and remaps apply): subscribes `cmd_vel` (Twist, or
/// TwistStamped when `enable_stamped_cmd_vel`; reliable depth 10, as Nav2's controller server,
/// teleop_twist_keyboard and `ros2 topic pub` publish it; a best-effort publisher does not match
/// a reliable reader), publishes `wheel_commands` (JointState: `name` = `joint_names`, `velocity` =
/// rad/s FL FR RL RR, `position`/`effort` empty; reliable depth 10).
async fn run_base_controller(
    core: &mut BaseCore,
    mut rt: NodeRuntime,
    params: Params<BaseControllerParams>,
) -> Result<(), NodeError> {
    let p0 = params.get();
    core.set_settings(p0.settings())
        .map_err(|e| NodeError::Settings(e.to_string()))?;
    let publisher = rt.publisher::<JointState>("wheel_commands", qos::reliable(10))?;
    let cmd_vel = CmdVelSubscription::new(&mut rt, "cmd_vel", p0.enable_stamped_cmd_vel)?;
    let clock = rt.clock();
    let shutdown = rt.shutdown();
    let mut version = params.version();
    let mut p = p0;
    let mut rate = clock.rate(Duration::from_secs_f64(1.0 / p.publish_rate_hz));
    let mut throttle = Throttle::default();
    let mut last_state = CommandState::NoCommand;

    let mut cmds = std::pin::pin!(cmd_vel.stream().map(|r| r.map(|(_, t)| twist_parts(&t))));
    tracing::info!(
        "base_controller: {} -> {} ({}), {} Hz, timeout {} s",
        rt.resolve("cmd_vel")?,
        rt.resolve("wheel_commands")?,
        if p.enable_stamped_cmd_vel {
            "TwistStamped"
        } else {
            "Twist"
        },
        p.publish_rate_hz,
        p.cmd_timeout_s
    );

    loop {
        let publish_now = tokio::select! {
            _ = shutdown.wait() => break,
            _ = rate.tick() => true,
            msg = cmds.next() => match msg {
                None => break,
                Some(Err(e)) => {
                    if throttle.ready("read", 5.0) {
                        tracing::warn!("cmd_vel: read error: {e}");
                    }
                    false
                }
                Some(Ok((lin, ang))) => {
                    match crate::base_core::planar_twist(lin, ang)
                        .and_then(|v: BodyTwist| core.on_cmd(v, clock.now_s()))
                    {
                        Ok(()) => p.publish_on_command,
                        Err(e) => {
                            tracing::warn!("{e}; keeping the previous command");
                            false
                        }
                    }
                }
            },
        };
        if params.version() != version {
            version = params.version();
            let np = params.get();
            match core.set_settings(np.settings()) {
                Ok(()) => {
                    if np.publish_rate_hz != p.publish_rate_hz {
                        rate = clock.rate(Duration::from_secs_f64(1.0 / np.publish_rate_hz));
                    }
                    p = np;
                }
                Err(e) => tracing::warn!("parameters not applied: {e}"),
            }
        }
        if !publish_now {
            continue;
        }
        let cmd = core.wheel_command(clock.now_s());
        if cmd.state != last_state {
            match cmd.state {
                CommandState::TimedOut => tracing::warn!("cmd_vel older than {} s: commanding zero", p.cmd_timeout_s),
                CommandState::Following => tracing::info!("following cmd_vel"),
                CommandState::NoCommand => {}
            }
            last_state = cmd.state;
        }
        let msg = JointState {
            header: Header::new(clock.now(), p.frame_id.clone()),
            name: p.joint_names.clone(),
            position: Vec::new(),
            velocity: cmd.speeds_rad_s.to_vec(),
            effort: Vec::new(),
        };
        if let Err(e) = publisher.async_publish(msg).await {
            if throttle.ready("write", 5.0) {
                tracing::warn!("wheel_commands: {e}");
            }
        }
    }
    // leave the wheels stopped
    let stop = JointState {
        header: Header::new(clock.now(), p.frame_id.clone()),
        name: p.joint_names.clone(),
        velocity: vec![0.0; 4],
        ..Default::default()
    };
    let _ = publisher.async_publish(stop).await;
    tracing::info!("base_controller: shut down");
    Ok(())
}
