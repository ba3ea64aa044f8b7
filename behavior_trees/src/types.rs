//! Port value types with Nav2's type names: poses, paths, goal lists and millisecond durations as
//! BT port values (newtypes around the `interfaces` messages, because of Rust's orphan rule).

use std::time::Duration;

use bt_runtime::PortValue;
use interfaces::builtin_interfaces::Time;
use interfaces::geometry_msgs::PoseStamped;
use interfaces::nav_msgs::Path;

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
    }
}
