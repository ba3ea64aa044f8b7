//! geometry_msgs: points, polygons, poses, twists, transforms and their stamped/covariance forms.

use crate::builtin_interfaces::Time;
use crate::std_msgs::Header;
use crate::Covariance36;

ros_msg! {
    /// geometry_msgs/Vector3.
    #[derive(Default, Copy)]
    pub struct Vector3("geometry_msgs", "Vector3") {
        /// x component.
        pub x: f64,
        /// y component.
        pub y: f64,
        /// z component.
        pub z: f64,
    }
}

ros_msg! {
    /// geometry_msgs/Point.
    #[derive(Default, Copy)]
    pub struct Point("geometry_msgs", "Point") {
        /// x (m).
        pub x: f64,
        /// y (m).
        pub y: f64,
        /// z (m).
        pub z: f64,
    }
}

ros_msg! {
    /// geometry_msgs/Point32 (float32: a vertex of a Polygon).
    #[derive(Default, Copy)]
    pub struct Point32("geometry_msgs", "Point32") {
        /// x (m).
        pub x: f32,
        /// y (m).
        pub y: f32,
        /// z (m).
        pub z: f32,
    }
}

ros_msg! {
    /// geometry_msgs/Polygon: vertices in order, the last joined to the first.
    #[derive(Default)]
    pub struct Polygon("geometry_msgs", "Polygon") {
        /// The vertices, in order.
        pub points: Vec<Point32>,
    }
}

ros_msg! {
    /// geometry_msgs/PolygonStamped (e.g. Nav2's `published_footprint`).
    #[derive(Default)]
    pub struct PolygonStamped("geometry_msgs", "PolygonStamped") {
        /// Frame and stamp.
        pub header: Header,
        /// The polygon.
        pub polygon: Polygon,
    }
}

ros_msg! {
    /// geometry_msgs/Quaternion (ROS default is the identity, w = 1).
    #[derive(Copy)]
    pub struct Quaternion("geometry_msgs", "Quaternion") {
        /// x (vector part).
        pub x: f64,
        /// y (vector part).
        pub y: f64,
        /// z (vector part).
        pub z: f64,
        /// w (scalar part).
        pub w: f64,
    }
}

impl Default for Quaternion {
    fn default() -> Self {
        Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        }
    }
}

ros_msg! {
    /// geometry_msgs/Pose.
    #[derive(Default, Copy)]
    pub struct Pose("geometry_msgs", "Pose") {
        /// Position (m).
        pub position: Point,
        /// Orientation (unit quaternion).
        pub orientation: Quaternion,
    }
}

impl Pose {
    /// A planar pose: (x, y) in m, yaw in rad.
    pub fn from_xy_yaw(x_m: f64, y_m: f64, yaw_rad: f64) -> Self {
        Pose {
            position: Point { x: x_m, y: y_m, z: 0.0 },
            orientation: crate::yaw_to_quaternion(yaw_rad),
        }
    }
    /// (x m, y m, yaw rad) of this pose.
    pub fn xy_yaw(&self) -> (f64, f64, f64) {
        (
            self.position.x,
            self.position.y,
            crate::quaternion_to_yaw(&self.orientation),
        )
    }
}

ros_msg! {
    /// geometry_msgs/PoseStamped.
    #[derive(Default)]
    pub struct PoseStamped("geometry_msgs", "PoseStamped") {
        /// Frame and stamp.
        pub header: Header,
        /// The pose.
        pub pose: Pose,
    }
}

impl PoseStamped {
    /// A planar pose in `frame` at `stamp`.
    pub fn from_xy_yaw(frame: &str, stamp: Time, x_m: f64, y_m: f64, yaw_rad: f64) -> Self {
        PoseStamped {
            header: Header::new(stamp, frame),
            pose: Pose::from_xy_yaw(x_m, y_m, yaw_rad),
        }
    }
}

ros_msg! {
    /// geometry_msgs/PoseWithCovariance.
    #[derive(Default)]
    pub struct PoseWithCovariance("geometry_msgs", "PoseWithCovariance") {
        /// The pose.
        pub pose: Pose,
        /// Row-major 6x6 covariance of (x, y, z, rot x, rot y, rot z).
        pub covariance: Covariance36,
    }
}

ros_msg! {
    /// geometry_msgs/Twist (linear m/s, angular rad/s).
    #[derive(Default, Copy)]
    pub struct Twist("geometry_msgs", "Twist") {
        /// Linear velocity (m/s).
        pub linear: Vector3,
        /// Angular velocity (rad/s).
        pub angular: Vector3,
    }
}

impl Twist {
    /// A planar twist: vx, vy (m/s), wz (rad/s).
    pub fn planar(vx_m_s: f64, vy_m_s: f64, wz_rad_s: f64) -> Self {
        Twist {
            linear: Vector3 {
                x: vx_m_s,
                y: vy_m_s,
                z: 0.0,
            },
            angular: Vector3 {
                x: 0.0,
                y: 0.0,
                z: wz_rad_s,
            },
        }
    }
    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        [
            self.linear.x,
            self.linear.y,
            self.linear.z,
            self.angular.x,
            self.angular.y,
            self.angular.z,
        ]
        .iter()
        .all(|v| v.is_finite())
    }
}

ros_msg! {
    /// geometry_msgs/TwistStamped.
    #[derive(Default)]
    pub struct TwistStamped("geometry_msgs", "TwistStamped") {
        /// Frame and stamp.
        pub header: Header,
        /// The twist.
        pub twist: Twist,
    }
}

ros_msg! {
    /// geometry_msgs/TwistWithCovariance.
    #[derive(Default)]
    pub struct TwistWithCovariance("geometry_msgs", "TwistWithCovariance") {
        /// The twist.
        pub twist: Twist,
        /// Row-major 6x6 covariance.
        pub covariance: Covariance36,
    }
}

ros_msg! {
    /// geometry_msgs/Transform.
    #[derive(Default, Copy)]
    pub struct Transform("geometry_msgs", "Transform") {
        /// Translation (m).
        pub translation: Vector3,
        /// Rotation (unit quaternion).
        pub rotation: Quaternion,
    }
}

ros_msg! {
    /// geometry_msgs/TransformStamped: `header.frame_id` is the parent, `child_frame_id` the child.
    #[derive(Default)]
    pub struct TransformStamped("geometry_msgs", "TransformStamped") {
        /// Stamp and parent frame.
        pub header: Header,
        /// Child frame.
        pub child_frame_id: String,
        /// Pose of the child in the parent.
        pub transform: Transform,
    }
}

impl TransformStamped {
    /// A planar transform parent -> child.
    pub fn planar(stamp: Time, parent: &str, child: &str, x_m: f64, y_m: f64, yaw_rad: f64) -> Self {
        TransformStamped {
            header: Header::new(stamp, parent),
            child_frame_id: child.to_string(),
            transform: Transform {
                translation: Vector3 { x: x_m, y: y_m, z: 0.0 },
                rotation: crate::yaw_to_quaternion(yaw_rad),
            },
        }
    }
}
