//! The `obstacle_layer` node (feature `node`): both laser scans and the robot pose (odometry) in,
//! [`ObstacleLayer`] in the middle, `obstacles` (omninav_msgs/ObstacleArray) and
//! `obstacle_markers` (visualization_msgs/MarkerArray) and `~/published_footprint`
//! (geometry_msgs/PolygonStamped, as Nav2's `<costmap>/published_footprint`) out, and a Nav2-style
//! clear service `~/clear_entirely_obstacle_layer` (nav2_msgs/srv/ClearEntireCostmap, as Nav2's
//! `<costmap>/clear_entirely_<costmap>`).
//!
//! ```no_run
//! # async fn demo() -> Result<(), Box<dyn std::error::Error>> {
//! use obstacle_layer::node::ObstacleLayerNode;
//! use ros_node::NodeConfig;
//! let node = ros_node::spawn::<ObstacleLayerNode>(NodeConfig::new("obstacle_layer", 32))?;
//! node.stop(std::time::Duration::from_secs(5)).await?;
//! # Ok(()) }
//! ```

use crate::layer::{LayerError, LayerSettings, ObstacleLayer, ScanView};
use crate::{Footprint, ObstacleSet, Pose2D, CIRCLE_VERTICES};
use futures::StreamExt;
use interfaces::builtin_interfaces::{Duration as RosDuration, Time};
use interfaces::geometry_msgs::{Point32, Polygon, PolygonStamped, Pose, Vector3};
use interfaces::nav2_msgs::{ClearEntireCostmap, ClearEntireCostmapResponse};
use interfaces::nav_msgs::Odometry;
use interfaces::omninav_msgs::{Obstacle, ObstacleArray};
use interfaces::sensor_msgs::LaserScan;
use interfaces::std_msgs::{ColorRGBA, Header};
use interfaces::tf2_msgs::TFMessage;
use interfaces::visualization_msgs::{Marker, MarkerArray};
use params::{NodeParams, ParamError, ParamSpec, Params};
use ros_node::{qos, Node, NodeRuntime};
use std::collections::HashMap;
use std::time::{Duration, Instant};
use thiserror::Error;

/// Why the node stopped with an error.
#[derive(Debug, Error)]
pub enum NodeError {
    /// The runtime could not create an endpoint.
    #[error(transparent)]
    Runtime(#[from] ros_node::RuntimeError),
    /// The parameters do not make a valid layer (names the field).
    #[error("invalid settings: {0}")]
    Settings(#[from] LayerError),
}

/// Parameters of `obstacle_layer` (names as `ros2 param list` shows them).
#[derive(Debug, Clone, PartialEq)]
pub struct ObstacleLayerParams {
    /// `d_max_m`: scan points farther from the robot are ignored (m), [0.1, 100], default 3.
    pub d_max_m: f64,
    /// `safety_radius_m`: radius R of each scan circle (m), [0.01, 10], default 0.2.
    pub safety_radius_m: f64,
    /// `max_circles`: bound on published scan circles (nearest kept), [1, 10000], default 64.
    pub max_circles: usize,
    /// `decay_s`: detections not renewed for this long are forgotten (s), [0.01, 3600], default 2.
    pub decay_s: f64,
    /// `min_points_per_circle`: smaller clusters are noise, [1, 1000], default 1.
    pub min_points_per_circle: usize,
    /// `merge_tolerance_m`: a cluster inside a known circle up to this is merged (m), [0, 10], default 0.05.
    pub merge_tolerance_m: f64,
    /// `max_memory`: detections kept at most, [1, 1000000], default 512 (>= max_circles).
    pub max_memory: usize,
    /// `known_obstacles`: previously known circles, flat [x, y, r, ...] in `global_frame` (m).
    pub known_obstacles: Vec<f64>,
    /// `publish_rate_hz`: rate of `obstacles` and `obstacle_markers` (Hz), [0.5, 200], default 20.
    pub publish_rate_hz: f64,
    /// `global_frame`: frame of the odometry pose and of the output, default `odom`.
    pub global_frame: String,
    /// `base_frame`: robot frame of the laser mounts, default `base_link`.
    pub base_frame: String,
    /// `laser_frames`: lasers whose mount is known without tf (read-only).
    pub laser_frames: Vec<String>,
    /// `laser_poses`: their mounts base_frame -> laser, flat [x, y, yaw, ...] (read-only).
    pub laser_poses: Vec<f64>,
    /// `use_tf_static`: learn or update mounts from `/tf_static` base_frame -> laser (read-only), default true.
    pub use_tf_static: bool,
    /// `publish_markers`: publish the MarkerArray, default true.
    pub publish_markers: bool,
    /// `robot_radius`: radius of the circular footprint published as `~/published_footprint` (m),
    /// [0, 10], default 0.2 (Nav2's name; unused when `footprint_points` is set).
    pub robot_radius_m: f64,
    /// `footprint_points`: footprint polygon in `base_frame`, flat [x, y, ...] (m), >= 3 vertices;
    /// empty (default) = the circle of `robot_radius`.
    pub footprint_points: Vec<f64>,
}

impl Default for ObstacleLayerParams {
    fn default() -> Self {
        let s = LayerSettings::default();
        Self {
            d_max_m: s.d_max_m,
            safety_radius_m: s.safety_radius_m,
            max_circles: s.max_circles,
            decay_s: s.decay_s,
            min_points_per_circle: s.min_points_per_circle,
            merge_tolerance_m: s.merge_tolerance_m,
            max_memory: s.max_memory,
            known_obstacles: Vec::new(),
            publish_rate_hz: 20.0,
            global_frame: "odom".into(),
            base_frame: "base_link".into(),
            laser_frames: vec!["laser_front".into(), "laser_rear".into()],
            laser_poses: vec![0.35, 0.0, 0.0, -0.35, 0.0, std::f64::consts::PI],
            use_tf_static: true,
            publish_markers: true,
            robot_radius_m: 0.2,
            footprint_points: Vec::new(),
        }
    }
}

impl NodeParams for ObstacleLayerParams {
    fn specs() -> Vec<ParamSpec<Self>> {
        vec![
            Self::param(
                "d_max_m",
                "ignore scan points farther from the robot (m)",
                |p| &p.d_max_m,
                |p| &mut p.d_max_m,
            )
            .range(0.1, 100.0),
            Self::param(
                "safety_radius_m",
                "radius R of each scan circle (m)",
                |p| &p.safety_radius_m,
                |p| &mut p.safety_radius_m,
            )
            .range(0.01, 10.0),
            Self::param(
                "max_circles",
                "at most this many scan circles, nearest first",
                |p| &p.max_circles,
                |p| &mut p.max_circles,
            )
            .range(1.0, 10_000.0),
            Self::param(
                "decay_s",
                "forget detections not renewed for this long (s)",
                |p| &p.decay_s,
                |p| &mut p.decay_s,
            )
            .range(0.01, 3600.0),
            Self::param(
                "min_points_per_circle",
                "clusters with fewer points are dropped as noise",
                |p| &p.min_points_per_circle,
                |p| &mut p.min_points_per_circle,
            )
            .range(1.0, 1000.0),
            Self::param(
                "merge_tolerance_m",
                "a cluster inside a known circle up to this distance is merged into it (m)",
                |p| &p.merge_tolerance_m,
                |p| &mut p.merge_tolerance_m,
            )
            .range(0.0, 10.0),
            Self::param(
                "max_memory",
                "detections kept at most",
                |p| &p.max_memory,
                |p| &mut p.max_memory,
            )
            .range(1.0, 1e6),
            Self::param(
                "known_obstacles",
                "previously known circles, flat [x m, y m, r m, ...] in global_frame",
                |p| &p.known_obstacles,
                |p| &mut p.known_obstacles,
            )
            .range(-1e6, 1e6),
            Self::param(
                "publish_rate_hz",
                "rate of obstacles and markers (Hz)",
                |p| &p.publish_rate_hz,
                |p| &mut p.publish_rate_hz,
            )
            .range(0.5, 200.0),
            Self::param(
                "global_frame",
                "frame of the odometry pose and the output",
                |p| &p.global_frame,
                |p| &mut p.global_frame,
            ),
            Self::param(
                "base_frame",
                "robot frame of the laser mounts",
                |p| &p.base_frame,
                |p| &mut p.base_frame,
            ),
            Self::param(
                "laser_frames",
                "lasers with a mount known without tf",
                |p| &p.laser_frames,
                |p| &mut p.laser_frames,
            )
            .read_only(),
            Self::param(
                "laser_poses",
                "their mounts base_frame -> laser, flat [x m, y m, yaw rad, ...]",
                |p| &p.laser_poses,
                |p| &mut p.laser_poses,
            )
            .range(-100.0, 100.0)
            .read_only(),
            Self::param(
                "use_tf_static",
                "learn or update laser mounts from /tf_static",
                |p| &p.use_tf_static,
                |p| &mut p.use_tf_static,
            )
            .read_only(),
            Self::param(
                "publish_markers",
                "publish obstacle_markers",
                |p| &p.publish_markers,
                |p| &mut p.publish_markers,
            ),
            Self::param(
                "robot_radius",
                "radius of the circular footprint published on ~/published_footprint (m)",
                |p| &p.robot_radius_m,
                |p| &mut p.robot_radius_m,
            )
            .range(0.0, 10.0),
            Self::param(
                "footprint_points",
                "footprint polygon in base_frame, flat [x m, y m, ...]; empty = circle of robot_radius",
                |p| &p.footprint_points,
                |p| &mut p.footprint_points,
            )
            .range(-100.0, 100.0),
        ]
    }

    fn validate(&self) -> Result<(), ParamError> {
        self.settings().validate().map_err(|e| match e {
            LayerError::Invalid { field, message } => ParamError::invalid(field, message),
            other => ParamError::invalid("d_max_m", other.to_string()),
        })?;
        if self.laser_poses.len() != 3 * self.laser_frames.len() {
            return Err(ParamError::invalid(
                "laser_poses",
                format!(
                    "must hold 3 values per laser_frames entry ({} frames)",
                    self.laser_frames.len()
                ),
            ));
        }
        if !self.known_obstacles.len().is_multiple_of(3) {
            return Err(ParamError::invalid("known_obstacles", "must be triples [x, y, r]"));
        }
        if let Some(i) = self.known_obstacles.chunks(3).position(|c| c[2] < 0.0) {
            return Err(ParamError::invalid(
                "known_obstacles",
                format!("radius of circle {i} must be >= 0"),
            ));
        }
        self.footprint().map_err(|e| match e {
            LayerError::Invalid { field, message } => ParamError::invalid(field, message),
            other => ParamError::invalid("footprint_points", other.to_string()),
        })?;
        Ok(())
    }
}

impl ObstacleLayerParams {
    /// The core's settings.
    pub fn settings(&self) -> LayerSettings {
        LayerSettings {
            d_max_m: self.d_max_m,
            safety_radius_m: self.safety_radius_m,
            max_circles: self.max_circles,
            decay_s: self.decay_s,
            min_points_per_circle: self.min_points_per_circle,
            merge_tolerance_m: self.merge_tolerance_m,
            max_memory: self.max_memory,
        }
    }

    /// The footprint in `base_frame`: `footprint_points` when given, else the circle of
    /// `robot_radius` ([`CIRCLE_VERTICES`] vertices, as Nav2's).
    pub fn footprint(&self) -> Result<Footprint, LayerError> {
        if self.footprint_points.is_empty() {
            Footprint::circle(self.robot_radius_m, CIRCLE_VERTICES)
        } else {
            Footprint::from_flat(&self.footprint_points)
        }
    }

    fn known(&self) -> Vec<[f64; 3]> {
        self.known_obstacles
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect()
    }
}

/// The ObstacleArray for a published set.
pub fn to_obstacle_array(set: &ObstacleSet, frame: &str, stamp: Time) -> ObstacleArray {
    ObstacleArray {
        header: Header::new(stamp, frame),
        obstacles: set
            .circles
            .iter()
            .enumerate()
            .map(|(i, c)| Obstacle {
                x: c.x_m,
                y: c.y_m,
                radius: c.radius_m,
                source: if i < set.known {
                    Obstacle::SOURCE_KNOWN
                } else {
                    Obstacle::SOURCE_SCAN
                },
                id: set.ids[i],
                last_seen: Time::from_secs_f64(set.last_seen_s[i]),
            })
            .collect(),
    }
}

/// The PolygonStamped of footprint vertices already in `frame` (m; float32 on the wire, z = 0).
pub fn to_polygon_stamped(vertices_m: &[[f64; 2]], frame: &str, stamp: Time) -> PolygonStamped {
    PolygonStamped {
        header: Header::new(stamp, frame),
        polygon: Polygon {
            points: vertices_m
                .iter()
                .map(|v| Point32 {
                    x: v[0] as f32,
                    y: v[1] as f32,
                    z: 0.0,
                })
                .collect(),
        },
    }
}

/// The MarkerArray for RViz: a DELETEALL, then one flat cylinder per circle (known: blue, scan: red).
pub fn to_markers(set: &ObstacleSet, frame: &str, stamp: Time) -> MarkerArray {
    let mut markers = vec![Marker {
        header: Header::new(stamp, frame),
        action: Marker::DELETEALL,
        ..Default::default()
    }];
    for (i, c) in set.circles.iter().enumerate() {
        let known = i < set.known;
        markers.push(Marker {
            header: Header::new(stamp, frame),
            ns: if known { "known" } else { "scan" }.into(),
            id: set.ids[i] as i32,
            r#type: Marker::CYLINDER,
            action: Marker::ADD,
            pose: Pose::from_xy_yaw(c.x_m, c.y_m, 0.0),
            scale: Vector3 {
                x: 2.0 * c.radius_m,
                y: 2.0 * c.radius_m,
                z: 0.05,
            },
            color: if known {
                ColorRGBA {
                    r: 0.2,
                    g: 0.4,
                    b: 1.0,
                    a: 0.6,
                }
            } else {
                ColorRGBA {
                    r: 1.0,
                    g: 0.2,
                    b: 0.1,
                    a: 0.6,
                }
            },
            lifetime: RosDuration::default(),
            ..Default::default()
        });
    }
    MarkerArray { markers }
}

struct Warn(HashMap<String, Instant>);

impl Warn {
    fn ready(&mut self, key: &str) -> bool {
        let now = Instant::now();
        match self.0.get(key) {
            Some(t) if now.duration_since(*t) < Duration::from_secs(5) => false,
            _ => {
                self.0.insert(key.to_string(), now);
                true
            }
        }
    }
}

/// The `obstacle_layer` node: the layer (its detections and mounts) outlives one participant.
#[derive(Debug)]
pub struct ObstacleLayerNode {
    layer: ObstacleLayer,
}

impl Node for ObstacleLayerNode {
    const NAME: &'static str = "obstacle_layer";
    type Params = ObstacleLayerParams;
    type Error = NodeError;

    fn configure(params: &Params<ObstacleLayerParams>) -> Result<Self, NodeError> {
        let p = params.get();
        let mut layer = ObstacleLayer::new(p.settings())?;
        for (i, f) in p.laser_frames.iter().enumerate() {
            let m = &p.laser_poses[3 * i..3 * i + 3];
            layer.set_mount(f, Pose2D::new(m[0], m[1], m[2]))?;
        }
        Ok(ObstacleLayerNode { layer })
    }

    fn run(
        &mut self,
        rt: NodeRuntime,
        params: Params<ObstacleLayerParams>,
    ) -> impl std::future::Future<Output = Result<(), NodeError>> + Send + '_ {
        run_obstacle_layer(&mut self.layer, rt, params)
    }
}

/// Runs `obstacle_layer` on `rt` until `rt.shutdown()` fires.
///
/// Topics: subscribes `scan_front` and `scan_rear` (LaserScan, best effort 5), `odom`
/// (nav_msgs/Odometry, best effort 5: the robot pose in `global_frame`), `known_obstacles` (ObstacleArray:
/// replaces the topic part of the known list; the parameter part stays) and `/tf_static`
/// (laser mounts); publishes `obstacles` (ObstacleArray in `global_frame`, reliable 10),
/// `obstacle_markers` (MarkerArray) and `~/published_footprint` (PolygonStamped: the footprint at
/// the latest odometry pose, in `global_frame`, reliable 10) at `publish_rate_hz`, from the first
/// odometry on; serves
/// `~/clear_entirely_obstacle_layer` (nav2_msgs/srv/ClearEntireCostmap): forgets every scan
/// detection and publishes at once. Scans are stamped with the node clock at arrival (so decay
/// works whatever the sender's clock); a scan before any odometry, or in a frame with no known
/// mount, is dropped with a (throttled) warning.
async fn run_obstacle_layer(
    layer: &mut ObstacleLayer,
    mut rt: NodeRuntime,
    params: Params<ObstacleLayerParams>,
) -> Result<(), NodeError> {
    let mut p = params.get();
    let clock = rt.clock();
    let mut known_param = p.known();
    let mut known_topic: Vec<[f64; 3]> = Vec::new();
    layer.set_known_at(&known_param, clock.now_s())?;

    let obstacles_pub = rt.publisher::<ObstacleArray>("obstacles", qos::reliable(10))?;
    let markers_pub = rt.publisher::<MarkerArray>("obstacle_markers", qos::reliable(10))?;
    let footprint_pub = rt.publisher::<PolygonStamped>("~/published_footprint", qos::reliable(10))?;
    let mut footprint = p.footprint()?;
    let front = rt.subscription::<LaserScan>("scan_front", qos::sensor_data())?;
    let rear = rt.subscription::<LaserScan>("scan_rear", qos::sensor_data())?;
    // Best effort: matches reliable and best-effort odometry publishers alike (a reliable reader
    // would never connect to a best-effort source); only the latest pose matters here.
    let odom = rt.subscription::<Odometry>("odom", qos::sensor_data())?;
    let known_sub = rt.subscription::<ObstacleArray>("known_obstacles", qos::reliable(10))?;
    let tf_static = if p.use_tf_static {
        Some(rt.subscription::<TFMessage>("/tf_static", qos::tf_static())?)
    } else {
        None
    };
    let clear = rt.service_server::<ClearEntireCostmap>("~/clear_entirely_obstacle_layer")?;
    tracing::info!(
        "obstacle_layer: {} + {} -> {}; footprint {}; clear service {}",
        rt.resolve("scan_front")?,
        rt.resolve("scan_rear")?,
        rt.resolve("obstacles")?,
        rt.resolve("~/published_footprint")?,
        rt.resolve("~/clear_entirely_obstacle_layer")?
    );

    let shutdown = rt.shutdown();
    let mut warn = Warn(HashMap::new());
    let mut pose: Option<Pose2D> = None;
    let mut front_s = std::pin::pin!(front.async_stream());
    let mut rear_s = std::pin::pin!(rear.async_stream());
    let mut odom_s = std::pin::pin!(odom.async_stream());
    let mut known_s = std::pin::pin!(known_sub.async_stream());
    let mut tf_s = match &tf_static {
        Some(s) => s.async_stream().boxed(),
        None => futures::stream::pending().boxed(),
    };
    let mut clear_s = std::pin::pin!(clear.requests());
    let mut rate = clock.rate(Duration::from_secs_f64(1.0 / p.publish_rate_hz));
    let mut version = params.version();

    loop {
        let mut publish = false;
        let scan = tokio::select! {
            _ = shutdown.wait() => break,
            _ = rate.tick() => { publish = true; None }
            m = front_s.next() => m,
            m = rear_s.next() => m,
            m = odom_s.next() => {
                match m {
                    Some(Ok((o, _))) => {
                        let (x, y, yaw) = o.pose.pose.xy_yaw();
                        if o.header.frame_id != p.global_frame {
                            if warn.ready("odom frame") {
                                tracing::warn!(
                                    "odom in frame `{}` but global_frame is `{}`: ignored",
                                    o.header.frame_id, p.global_frame
                                );
                            }
                        } else if !(x.is_finite() && y.is_finite() && yaw.is_finite()) {
                            if warn.ready("odom nan") {
                                tracing::warn!("odom pose is not finite: ignored");
                            }
                        } else {
                            pose = Some(Pose2D::new(x, y, yaw));
                        }
                    }
                    Some(Err(e)) => tracing::warn!("odom: {e}"),
                    None => break,
                }
                None
            }
            m = known_s.next() => {
                match m {
                    Some(Ok((a, _))) if a.header.frame_id == p.global_frame || a.header.frame_id.is_empty() => {
                        known_topic = a.obstacles.iter().map(|o| [o.x, o.y, o.radius]).collect();
                        let all: Vec<[f64; 3]> = known_param.iter().chain(known_topic.iter()).copied().collect();
                        if let Err(e) = layer.set_known_at(&all, clock.now_s()) {
                            tracing::warn!("known_obstacles refused: {e}");
                        }
                    }
                    Some(Ok((a, _))) => tracing::warn!(
                        "known_obstacles in frame `{}`, not `{}`: ignored", a.header.frame_id, p.global_frame
                    ),
                    Some(Err(e)) => tracing::warn!("known_obstacles: {e}"),
                    None => break,
                }
                None
            }
            m = tf_s.next() => {
                if let Some(Ok((tf, _))) = m {
                    for t in &tf.transforms {
                        if t.header.frame_id == p.base_frame {
                            let tr = &t.transform.translation;
                            let yaw = interfaces::quaternion_to_yaw(&t.transform.rotation);
                            match layer.set_mount(&t.child_frame_id, Pose2D::new(tr.x, tr.y, yaw)) {
                                Ok(()) => tracing::debug!("mount of {} from /tf_static", t.child_frame_id),
                                Err(e) => tracing::warn!("/tf_static {}: {e}", t.child_frame_id),
                            }
                        }
                    }
                }
                None
            }
            r = clear_s.next() => {
                match r {
                    Some((id, _req)) => {
                        let n = layer.clear_scan_obstacles();
                        tracing::info!("clear_entirely_obstacle_layer: {n} detections forgotten");
                        clear.reply(id, ClearEntireCostmapResponse::default());
                        publish = true;
                    }
                    None => break,
                }
                None
            }
        };

        if let Some(m) = scan {
            match m {
                Ok((s, _)) => match pose {
                    None => {
                        if warn.ready("no pose") {
                            tracing::warn!("scan in `{}` dropped: no odometry yet", s.header.frame_id);
                        }
                    }
                    Some(robot) => {
                        let view = ScanView {
                            frame_id: &s.header.frame_id,
                            stamp_s: clock.now_s(),
                            angle_min_rad: s.angle_min as f64,
                            angle_increment_rad: s.angle_increment as f64,
                            range_min_m: s.range_min as f64,
                            range_max_m: s.range_max as f64,
                            ranges_m: &s.ranges,
                        };
                        if let Err(e) = layer.process_scan(&view, robot) {
                            if warn.ready(&s.header.frame_id) {
                                tracing::warn!("{e}");
                            }
                        }
                    }
                },
                Err(e) => tracing::warn!("scan: {e}"),
            }
        }

        if params.version() != version {
            version = params.version();
            let np = params.get();
            match layer.set_settings(np.settings()) {
                Ok(()) => {
                    if np.known_obstacles != p.known_obstacles {
                        known_param = np.known();
                        let all: Vec<[f64; 3]> = known_param.iter().chain(known_topic.iter()).copied().collect();
                        if let Err(e) = layer.set_known_at(&all, clock.now_s()) {
                            tracing::warn!("known_obstacles refused: {e}");
                        }
                    }
                    if np.publish_rate_hz != p.publish_rate_hz {
                        rate = clock.rate(Duration::from_secs_f64(1.0 / np.publish_rate_hz));
                    }
                    match np.footprint() {
                        Ok(f) => footprint = f,
                        Err(e) => tracing::warn!("footprint not applied: {e}"),
                    }
                    p = np;
                }
                Err(e) => tracing::warn!("parameters not applied: {e}"),
            }
        }

        if publish {
            let Some(robot) = pose else { continue };
            let set = layer.obstacles(clock.now_s(), robot);
            let stamp = clock.now();
            if let Err(e) = obstacles_pub
                .async_publish(to_obstacle_array(&set, &p.global_frame, stamp))
                .await
            {
                if warn.ready("publish") {
                    tracing::warn!("obstacles: {e}");
                }
            }
            if p.publish_markers {
                let _ = markers_pub
                    .async_publish(to_markers(&set, &p.global_frame, stamp))
                    .await;
            }
            let polygon = to_polygon_stamped(&footprint.at(robot), &p.global_frame, stamp);
            if let Err(e) = footprint_pub.async_publish(polygon).await {
                if warn.ready("footprint") {
                    tracing::warn!("published_footprint: {e}");
                }
            }
        }
    }
    tracing::info!("obstacle_layer: shut down");
    Ok(())
}
