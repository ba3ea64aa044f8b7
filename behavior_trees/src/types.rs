//! Port value types with Nav2's type names: poses, paths, goal lists, waypoint statuses, integer
//! lists and millisecond durations as BT port values (newtypes around the `interfaces` messages,
//! because of Rust's orphan rule), and the planar distances Nav2's nodes measure with.

use std::time::Duration;

use bt_runtime::PortValue;
use interfaces::builtin_interfaces::Time;
use interfaces::geometry_msgs::PoseStamped;
use interfaces::nav2_msgs::WaypointStatus;
use interfaces::nav_msgs::{Goals, Path};

/// A `geometry_msgs/PoseStamped` port (Nav2's `geometry_msgs::msg::PoseStamped`).
///
/// Literals: Nav2's `stamp_ns;frame_id;x;y;z;qx;qy;qz;qw` (9 fields), or our short form
/// `x;y;yaw` (m, m, rad; frame empty = the servers' world frame, as they accept; stamp 0).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PosePort(pub PoseStamped);

fn num(s: &str, what: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|e| format!("{what}: `{s}` is not a number ({e})"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{what}: `{s}` is not finite"))
    }
}

impl PortValue for PosePort {
    const TYPE_NAME: &'static str = "geometry_msgs::msg::PoseStamped";
    fn from_port_str(s: &str) -> Result<Self, String> {
        let parts: Vec<&str> = s.split(';').collect();
        match parts.len() {
            3 => {
                let x = num(parts[0], "x")?;
                let y = num(parts[1], "y")?;
                let yaw = num(parts[2], "yaw")?;
                Ok(PosePort(PoseStamped::from_xy_yaw("", Time::default(), x, y, yaw)))
            }
            9 => {
                let stamp: i64 = parts[0]
                    .trim()
                    .parse()
                    .map_err(|e| format!("stamp: `{}` is not an integer ({e})", parts[0]))?;
                let mut p = PoseStamped::default();
                p.header.stamp = Time::from_nanos(stamp);
                p.header.frame_id = parts[1].trim().to_string();
                p.pose.position.x = num(parts[2], "x")?;
                p.pose.position.y = num(parts[3], "y")?;
                p.pose.position.z = num(parts[4], "z")?;
                p.pose.orientation.x = num(parts[5], "qx")?;
                p.pose.orientation.y = num(parts[6], "qy")?;
                p.pose.orientation.z = num(parts[7], "qz")?;
                p.pose.orientation.w = num(parts[8], "qw")?;
                Ok(PosePort(p))
            }
            n => Err(format!(
                "a PoseStamped literal is `stamp_ns;frame;x;y;z;qx;qy;qz;qw` or `x;y;yaw`, got {n} fields"
            )),
        }
    }
    fn to_port_string(&self) -> String {
        let p = &self.0;
        let o = &p.pose.orientation;
        format!(
            "{};{};{};{};{};{};{};{};{}",
            p.header.stamp.to_nanos(),
            p.header.frame_id,
            p.pose.position.x,
            p.pose.position.y,
            p.pose.position.z,
            o.x,
            o.y,
            o.z,
            o.w
        )
    }
}

/// A `nav_msgs/Path` port (Nav2's `nav_msgs::msg::Path`). Literals: poses in the short form
/// `x;y;yaw` separated by `|` (frame empty = the servers' world frame), e.g. `0;0;0 | 1;0;0`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PathPort(pub Path);

impl PortValue for PathPort {
    const TYPE_NAME: &'static str = "nav_msgs::msg::Path";
    fn from_port_str(s: &str) -> Result<Self, String> {
        let mut path = Path::default();
        path.header.frame_id = String::new();
        for part in s.split('|').filter(|p| !p.trim().is_empty()) {
            path.poses.push(PosePort::from_port_str(part.trim())?.0);
        }
        Ok(PathPort(path))
    }
    fn to_port_string(&self) -> String {
        format!("Path of {} poses in `{}`", self.0.poses.len(), self.0.header.frame_id)
    }
}

/// A list of goal poses (Nav2 Kilted's `nav_msgs::msg::Goals`, NavigateThroughPoses' `goals`).
/// Literals as [`PathPort`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GoalsPort(pub Vec<PoseStamped>);

impl PortValue for GoalsPort {
    const TYPE_NAME: &'static str = "nav_msgs::msg::Goals";
    fn from_port_str(s: &str) -> Result<Self, String> {
        Ok(GoalsPort(PathPort::from_port_str(s)?.0.poses))
    }
    fn to_port_string(&self) -> String {
        format!("{} goals", self.0.len())
    }
}

impl GoalsPort {
    /// As `nav_msgs/Goals`; the header is the first pose's (the list carries none of its own).
    pub fn into_msg(self) -> Goals {
        Goals {
            header: self.0.first().map(|g| g.header.clone()).unwrap_or_default(),
            goals: self.0,
        }
    }
}

/// Nav2 Kilted's `std::vector<nav2_msgs::msg::WaypointStatus>` (NavigateThroughPoses' per-pose
/// outcome, read and written by `RemovePassedGoals`). No literal form: bind it to an entry.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WaypointStatusesPort(pub Vec<WaypointStatus>);

impl PortValue for WaypointStatusesPort {
    const TYPE_NAME: &'static str = "std::vector<nav2_msgs::msg::WaypointStatus>";
    fn from_port_str(s: &str) -> Result<Self, String> {
        Err(format!(
            "waypoint statuses have no literal form; bind the port to a blackboard entry, got `{s}`"
        ))
    }
    fn to_port_string(&self) -> String {
        format!("{} waypoint statuses", self.0.len())
    }
}

/// BT.CPP's `std::vector<int>`; literal `101;102;105` (`;`-separated, as BT.CPP's `convertFromString`).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct IntListPort(pub Vec<i32>);

impl PortValue for IntListPort {
    const TYPE_NAME: &'static str = "std::vector<int>";
    fn from_port_str(s: &str) -> Result<Self, String> {
        s.split(';')
            .map(str::trim)
            .filter(|p| !p.is_empty())
            .map(|p| p.parse::<i32>().map_err(|e| format!("`{p}` is not an integer ({e})")))
            .collect::<Result<Vec<_>, _>>()
            .map(IntListPort)
    }
    fn to_port_string(&self) -> String {
        self.0.iter().map(i32::to_string).collect::<Vec<_>>().join(";")
    }
}

/// A duration in whole milliseconds (Nav2's `std::chrono::milliseconds`: `server_timeout`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Millis(pub Duration);

impl Millis {
    /// `ms` milliseconds.
    pub const fn from_ms(ms: u64) -> Self {
        Millis(Duration::from_millis(ms))
    }
}

impl PortValue for Millis {
    const TYPE_NAME: &'static str = "std::chrono::milliseconds";
    fn from_port_str(s: &str) -> Result<Self, String> {
        let ms: u64 = s
            .trim()
            .parse()
            .map_err(|e| format!("`{s}` is not a whole number of milliseconds ({e})"))?;
        Ok(Millis::from_ms(ms))
    }
    fn to_port_string(&self) -> String {
        self.0.as_millis().to_string()
    }
}

/// Planar `(x, y, yaw)` of a pose (m, m, rad).
pub fn xy_yaw(p: &PoseStamped) -> (f64, f64, f64) {
    p.pose.xy_yaw()
}

/// Planar distance between two poses (m).
pub fn planar_distance(a: &PoseStamped, b: &PoseStamped) -> f64 {
    (a.pose.position.x - b.pose.position.x).hypot(a.pose.position.y - b.pose.position.y)
}

/// Length of a polyline of poses (m, planar; Nav2's `calculate_path_length`).
pub fn path_length(poses: &[PoseStamped]) -> f64 {
    poses.windows(2).map(|w| planar_distance(&w[0], &w[1])).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pose_literals_parse_in_both_forms() {
        let p = PosePort::from_port_str("1.5;-2;0").unwrap();
        assert_eq!(p.0.pose.position.x, 1.5);
        assert_eq!(p.0.header.frame_id, "", "the servers take an empty frame as their own");
        let q = PosePort::from_port_str("7;odom;1;2;0;0;0;0;1").unwrap();
        assert_eq!(q.0.header.frame_id, "odom");
        assert_eq!(q.0.header.stamp.to_nanos(), 7);
        assert_eq!(q.0.pose.position.y, 2.0);
        assert!(PosePort::from_port_str("1;2").unwrap_err().contains("2 fields"));
        assert!(PosePort::from_port_str("1;nan;0").is_err());
        let round = PosePort::from_port_str(&q.to_port_string()).unwrap();
        assert_eq!(round, q);
    }

    #[test]
    fn path_and_millis_literals() {
        let p = PathPort::from_port_str("0;0;0 | 1;0;0|2;1;0").unwrap();
        assert_eq!(p.0.poses.len(), 3);
        assert_eq!(Millis::from_port_str("250").unwrap(), Millis::from_ms(250));
        assert!(Millis::from_port_str("-1").is_err());
        assert_eq!(
            IntListPort::from_port_str("101; 104;105").unwrap().0,
            vec![101, 104, 105]
        );
        assert!(IntListPort::from_port_str("1;x").unwrap_err().contains("`x`"));
        assert!(WaypointStatusesPort::from_port_str("1").is_err());
    }
}
