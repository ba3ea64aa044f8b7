//! The `obstacle_layer` node (feature `node`): the scans of `scan_topics`, each placed by TF
//! (`global_frame <- header.frame_id` and `global_frame <- robot_base_frame` at its stamp), into
//! [`ObstacleLayer`], `obstacles` (omninav_msgs/ObstacleArray) and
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

use crate::layer::{LayerError, LayerSettings, ObstacleLayer, ScanPlacement, ScanView};
use crate::{Footprint, ObstacleSet, Pose2D, CIRCLE_VERTICES};
use futures::StreamExt;
use interfaces::builtin_interfaces::{Duration as RosDuration, Time};
use interfaces::geometry_msgs::{Point32, Polygon, PolygonStamped, Pose, Vector3};
use interfaces::nav2_msgs::{ClearEntireCostmap, ClearEntireCostmapResponse};
use interfaces::omninav_msgs::{Obstacle, ObstacleArray};
use interfaces::sensor_msgs::LaserScan;
use interfaces::std_msgs::{ColorRGBA, Header};
use interfaces::visualization_msgs::{Marker, MarkerArray};
use params::{NodeParams, ParamError, ParamSpec, Params};
use ros_node::tf::{tf_time, TfHandle, TfListener};
use ros_node::{qos, Node, NodeRuntime};
use std::collections::HashMap;
use std::time::{Duration, Instant};
use tf_buffer::{TfBufferSettings, TfError, Time as TfTime};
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
    /// `reorder_tolerance_s`: a scan this much older than its laser's newest is dropped (s),
    /// [0, 3600], default 0.5.
    pub reorder_tolerance_s: f64,
    /// `max_beams`: a scan with more beams is refused, [1, 1000000], default 20000.
    pub max_beams: usize,
    /// `max_lasers`: lasers (frames) tracked at most, [1, 1024], default 16.
    pub max_lasers: usize,
    /// `scan_topics`: the LaserScan topics (read-only), default `[scan_front, scan_rear]` (our
    /// simulator's two lasers).
    pub scan_topics: Vec<String>,
    /// `global_frame`: frame the scans are placed in and the obstacles published in (read-only),
    /// default `odom`.
    pub global_frame: String,
    /// `robot_base_frame`: the robot's frame in TF (read-only), default `base_link`.
    pub robot_base_frame: String,
    /// `transform_tolerance`: TF data up to this old is used for a scan or the robot pose (s),
    /// [0, 10], default 0.3 (Nav2's costmap default).
    pub transform_tolerance_s: f64,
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
            reorder_tolerance_s: s.reorder_tolerance_s,
            max_beams: s.max_beams,
            max_lasers: s.max_lasers,
            known_obstacles: Vec::new(),
            publish_rate_hz: 20.0,
            scan_topics: vec!["scan_front".into(), "scan_rear".into()],
            global_frame: "odom".into(),
            robot_base_frame: "base_link".into(),
            transform_tolerance_s: 0.3,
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
                "reorder_tolerance_s",
                "drop a scan this much older than the newest of its laser (s)",
                |p| &p.reorder_tolerance_s,
                |p| &mut p.reorder_tolerance_s,
            )
            .range(0.0, 3600.0),
            Self::param(
                "max_beams",
                "refuse a scan with more beams",
                |p| &p.max_beams,
                |p| &mut p.max_beams,
            )
            .range(1.0, 1e6),
            Self::param(
                "max_lasers",
                "lasers (frames) tracked at most",
                |p| &p.max_lasers,
                |p| &mut p.max_lasers,
            )
            .range(1.0, 1024.0),
            Self::param(
                "scan_topics",
                "sensor_msgs/LaserScan topics, each scan placed by TF from its header.frame_id",
                |p| &p.scan_topics,
                |p| &mut p.scan_topics,
            )
            .read_only(),
            Self::param(
                "global_frame",
                "frame the scans are placed in and the obstacles published in",
                |p| &p.global_frame,
                |p| &mut p.global_frame,
            )
            .read_only(),
            Self::param(
                "robot_base_frame",
                "the robot's frame in TF (d_max_m and the footprint are around it)",
                |p| &p.robot_base_frame,
                |p| &mut p.robot_base_frame,
            )
            .read_only(),
            Self::param(
                "transform_tolerance",
                "use TF data up to this old for a scan or the robot pose (s)",
                |p| &p.transform_tolerance_s,
                |p| &mut p.transform_tolerance_s,
            )
            .range(0.0, 10.0),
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
                "footprint polygon in robot_base_frame, flat [x m, y m, ...]; empty = circle of robot_radius",
                |p| &p.footprint_points,
                |p| &mut p.footprint_points,
            )
            .range(-100.0, 100.0),
        ]
    }

    fn renamed() -> &'static [(&'static str, &'static str)] {
        &[("base_frame", "robot_base_frame")]
    }

    fn validate(&self) -> Result<(), ParamError> {
        self.settings().validate().map_err(|e| match e {
            LayerError::Invalid { field, message } => ParamError::invalid(field, message),
            other => ParamError::invalid("d_max_m", other.to_string()),
        })?;
        if self.scan_topics.is_empty() || self.scan_topics.iter().any(String::is_empty) {
            return Err(ParamError::invalid(
                "scan_topics",
                "must name at least one topic, none empty",
            ));
        }
        if let Some(t) = self
            .scan_topics
            .iter()
            .enumerate()
            .find_map(|(i, t)| self.scan_topics[..i].contains(t).then_some(t))
        {
            return Err(ParamError::invalid("scan_topics", format!("`{t}` is listed twice")));
        }
        for (key, frame) in [
            ("global_frame", &self.global_frame),
            ("robot_base_frame", &self.robot_base_frame),
        ] {
            if frame.is_empty() {
                return Err(ParamError::invalid(key, "must not be empty"));
            }
        }
        if self.global_frame == self.robot_base_frame {
            return Err(ParamError::invalid(
                "robot_base_frame",
                format!("must differ from global_frame `{}`", self.global_frame),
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
            reorder_tolerance_s: self.reorder_tolerance_s,
            max_beams: self.max_beams,
            max_lasers: self.max_lasers,
        }
    }

    /// The footprint in `robot_base_frame`: `footprint_points` when given, else the circle of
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

/// How long a warning about one key (a frame, an endpoint) stays quiet after it was given.
const WARN_EVERY: Duration = Duration::from_secs(10);

/// Rate-limited warnings: one per key, then at most one per [`WARN_EVERY`], saying how many
/// were suppressed since.
#[derive(Default)]
struct Warn(HashMap<String, (Instant, u64)>);

impl Warn {
    /// Logs `message` for `key` unless one was logged less than [`WARN_EVERY`] ago.
    fn warn(&mut self, key: &str, message: impl FnOnce() -> String) {
        let now = Instant::now();
        match self.0.get_mut(key) {
            Some((t, quiet)) if now.duration_since(*t) < WARN_EVERY => *quiet += 1,
            Some((t, quiet)) => {
                tracing::warn!(
                    "{} ({} more like it in the last {:?})",
                    message(),
                    quiet,
                    now.duration_since(*t)
                );
                *t = now;
                *quiet = 0;
            }
            None => {
                tracing::warn!("{}", message());
                self.0.insert(key.to_string(), (now, 0));
            }
        }
    }
}

/// Where a scan stamped `time` in `frame` is: the laser's and the base's poses in `global_frame`
/// from TF (each with data up to `transform_tolerance` old). Never an assumed mount.
fn placement(tf: &TfHandle, p: &ObstacleLayerParams, frame: &str, time: TfTime) -> Result<ScanPlacement, TfError> {
    let pose = |source: &str| {
        tf.lookup(&p.global_frame, source, time, p.transform_tolerance_s)
            .map(|t| {
                let (x, y, yaw) = t.xy_yaw();
                Pose2D::new(x, y, yaw)
            })
    };
    Ok(ScanPlacement {
        sensor: pose(frame)?,
        base: pose(&p.robot_base_frame)?,
    })
}

/// The `obstacle_layer` node: the layer (its detections per laser) outlives one participant.
#[derive(Debug)]
pub struct ObstacleLayerNode {
    layer: ObstacleLayer,
}

impl Node for ObstacleLayerNode {
    const NAME: &'static str = "obstacle_layer";
    const INTERFACES: &'static str =
        "sub  <each of scan_topics>  sensor_msgs/LaserScan, best effort 5, placed by TF at its stamp
        sub  /tf, /tf_static        tf2_msgs/TFMessage (global_frame <- robot_base_frame, <- each scan frame)
        sub  known_obstacles        omninav_msgs/ObstacleArray, reliable 10
        pub  obstacles              omninav_msgs/ObstacleArray in global_frame at publish_rate_hz, reliable 10
        pub  obstacle_markers       visualization_msgs/MarkerArray (publish_markers), reliable 10
        pub  ~/published_footprint  geometry_msgs/PolygonStamped in global_frame, reliable 10
        srv  ~/clear_entirely_obstacle_layer  nav2_msgs/srv/ClearEntireCostmap";
    type Params = ObstacleLayerParams;
    type Error = NodeError;

    fn configure(params: &Params<ObstacleLayerParams>) -> Result<Self, NodeError> {
        Ok(ObstacleLayerNode {
            layer: ObstacleLayer::new(params.get().settings())?,
        })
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
/// Topics: subscribes every topic of `scan_topics` (sensor_msgs/LaserScan, best effort 5),
/// `/tf` and `/tf_static` (the robot pose `global_frame <- robot_base_frame` and each scan's
/// `global_frame <- header.frame_id` at its `header.stamp`; stamp 0 = the latest TF and the
/// node's clock), `known_obstacles` (ObstacleArray: replaces the topic part of the known list;
/// the parameter part stays); publishes `obstacles` (ObstacleArray in `global_frame`, reliable
/// 10), `obstacle_markers` (MarkerArray) and `~/published_footprint` (PolygonStamped: the
/// footprint at the latest robot pose, in `global_frame`, reliable 10) at `publish_rate_hz`,
/// once TF gives the robot pose; serves `~/clear_entirely_obstacle_layer`
/// (nav2_msgs/srv/ClearEntireCostmap): forgets every scan detection and publishes at once.
/// A scan TF cannot place (unknown frame, no data at its stamp within `transform_tolerance`)
/// or the core refuses is dropped, never integrated, with a warning per frame (rate-limited).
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
    let mut scan_subs = Vec::with_capacity(p.scan_topics.len());
    for topic in &p.scan_topics {
        scan_subs.push(rt.subscription::<LaserScan>(topic, qos::sensor_data())?);
    }
    let known_sub = rt.subscription::<ObstacleArray>("known_obstacles", qos::reliable(10))?;
    let listener = TfListener::new(&mut rt, TfBufferSettings::default())?;
    let tf = listener.handle();
    let clear = rt.service_server::<ClearEntireCostmap>("~/clear_entirely_obstacle_layer")?;
    let resolved: Vec<String> = p.scan_topics.iter().map(|t| rt.resolve(t)).collect::<Result<_, _>>()?;
    tracing::info!(
        "obstacle_layer: {} placed by TF in `{}` (robot `{}`) -> {}; footprint {}; clear service {}",
        resolved.join(", "),
        p.global_frame,
        p.robot_base_frame,
        rt.resolve("obstacles")?,
        rt.resolve("~/published_footprint")?,
        rt.resolve("~/clear_entirely_obstacle_layer")?
    );

    let shutdown = rt.shutdown();
    let mut warn = Warn::default();
    let mut scans = futures::stream::select_all(
        scan_subs
            .iter()
            .enumerate()
            .map(|(i, s)| s.async_stream().map(move |m| (i, m)).boxed()),
    );
    let mut known_s = std::pin::pin!(known_sub.async_stream());
    let mut clear_s = std::pin::pin!(clear.requests());
    let mut rate = clock.rate(Duration::from_secs_f64(1.0 / p.publish_rate_hz));
    let mut version = params.version();

    loop {
        let mut publish = false;
        tokio::select! {
            _ = shutdown.wait() => break,
            _ = rate.tick() => publish = true,
            m = scans.next() => match m {
                Some((i, Ok((s, _)))) => {
                    let frame = s.header.frame_id.as_str();
                    let stamp = tf_time(&s.header.stamp);
                    let stamp_s = if stamp == TfTime::LATEST { clock.now_s() } else { stamp.as_nanos() as f64 * 1e-9 };
                    match placement(&tf, &p, frame, stamp) {
                        Err(e) => warn.warn(frame, || format!(
                            "scan on {} in `{frame}` dropped: no transform to `{}`: {e}",
                            resolved[i], p.global_frame
                        )),
                        Ok(at) => {
                            let view = ScanView {
                                frame_id: frame,
                                stamp_s,
                                angle_min_rad: f64::from(s.angle_min),
                                angle_increment_rad: f64::from(s.angle_increment),
                                range_min_m: f64::from(s.range_min),
                                range_max_m: f64::from(s.range_max),
                                ranges_m: &s.ranges,
                            };
                            if let Err(e) = layer.process_scan(&view, at) {
                                warn.warn(frame, || format!("{} : {e}", resolved[i]));
                            }
                        }
                    }
                }
                Some((i, Err(e))) => warn.warn(&resolved[i], || format!("{}: unreadable scan: {e}", resolved[i])),
                None => break,
            },
            m = known_s.next() => match m {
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
            },
            r = clear_s.next() => match r {
                Some((id, _req)) => {
                    let n = layer.clear_scan_obstacles();
                    tracing::info!("clear_entirely_obstacle_layer: {n} detections forgotten");
                    clear.reply(id, ClearEntireCostmapResponse::default());
                    publish = true;
                }
                None => break,
            },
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
            let robot = match tf.lookup(
                &p.global_frame,
                &p.robot_base_frame,
                TfTime::LATEST,
                p.transform_tolerance_s,
            ) {
                Ok(t) => {
                    let (x, y, yaw) = t.xy_yaw();
                    Pose2D::new(x, y, yaw)
                }
                Err(e) => {
                    warn.warn("robot pose", || {
                        format!(
                            "nothing published: no robot pose `{}` in `{}`: {e}",
                            p.robot_base_frame, p.global_frame
                        )
                    });
                    continue;
                }
            };
            let set = layer.obstacles(clock.now_s(), robot);
            let stamp = clock.now();
            if let Err(e) = obstacles_pub
                .async_publish(to_obstacle_array(&set, &p.global_frame, stamp))
                .await
            {
                warn.warn("publish", || format!("obstacles: {e}"));
            }
            if p.publish_markers {
                let _ = markers_pub
                    .async_publish(to_markers(&set, &p.global_frame, stamp))
                    .await;
            }
            let polygon = to_polygon_stamped(&footprint.at(robot), &p.global_frame, stamp);
            if let Err(e) = footprint_pub.async_publish(polygon).await {
                warn.warn("footprint", || format!("published_footprint: {e}"));
            }
        }
    }
    drop(listener);
    tracing::info!("obstacle_layer: shut down");
    Ok(())
}
