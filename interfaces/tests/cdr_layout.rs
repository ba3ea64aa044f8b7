//! The CDR bytes of a Twist, a LaserScan and a PolygonStamped against hand-computed layouts (little endian, no
//! encapsulation header: that is added by the DDS layer), and round trips of the larger types.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use interfaces::builtin_interfaces::Time;
use interfaces::geometry_msgs::{Point32, Polygon, PolygonStamped, Twist};
use interfaces::nav_msgs::Odometry;
use interfaces::sensor_msgs::LaserScan;
use interfaces::std_msgs::Header;
use interfaces::visualization_msgs::{Marker, MarkerArray};
use rustdds::serialization::to_writer_with_rep_id;
use rustdds::RepresentationIdentifier;

fn cdr<T: serde::Serialize>(v: &T) -> Vec<u8> {
    let mut buf = Vec::new();
    to_writer_with_rep_id(&mut buf, v, RepresentationIdentifier::CDR_LE).unwrap();
    buf
}

fn back<T: serde::de::DeserializeOwned + 'static>(b: &[u8]) -> T {
    use rustdds::no_key::DeserializerAdapter;
    rustdds::CDRDeserializerAdapter::<T>::from_bytes(b, RepresentationIdentifier::CDR_LE).unwrap()
}

#[test]
fn twist_is_six_float64() {
    let t = Twist::planar(1.0, -2.0, 0.5);
    let b = cdr(&t);
    let mut want = Vec::new();
    for v in [1.0f64, -2.0, 0.0, 0.0, 0.0, 0.5] {
        want.extend_from_slice(&v.to_le_bytes());
    }
    assert_eq!(b, want);
    assert_eq!(back::<Twist>(&b), t);
}

#[test]
fn laser_scan_layout() {
    let s = LaserScan {
        header: Header {
            stamp: Time { sec: 7, nanosec: 9 },
            frame_id: "laser".into(),
        },
        angle_min: -1.0,
        angle_max: 1.0,
        angle_increment: 0.5,
        time_increment: 0.0,
        scan_time: 0.1,
        range_min: 0.05,
        range_max: 10.0,
        ranges: vec![1.5, f32::INFINITY],
        intensities: vec![],
    };
    let b = cdr(&s);
    let mut w = Vec::new();
    w.extend_from_slice(&7i32.to_le_bytes());
    w.extend_from_slice(&9u32.to_le_bytes());
    w.extend_from_slice(&6u32.to_le_bytes()); // "laser" + NUL
    w.extend_from_slice(b"laser\0");
    w.extend_from_slice(&[0, 0]); // pad to 4 for float32 (offset 18 -> 20)
    for v in [-1.0f32, 1.0, 0.5, 0.0, 0.1, 0.05, 10.0] {
        w.extend_from_slice(&v.to_le_bytes());
    }
    w.extend_from_slice(&2u32.to_le_bytes());
    w.extend_from_slice(&1.5f32.to_le_bytes());
    w.extend_from_slice(&f32::INFINITY.to_le_bytes());
    w.extend_from_slice(&0u32.to_le_bytes());
    assert_eq!(b, w);
    let r: LaserScan = back(&b);
    assert_eq!(r.header.frame_id, "laser");
    assert_eq!(r.ranges[1], f32::INFINITY);
}

#[test]
fn polygon_stamped_layout() {
    let p = PolygonStamped {
        header: Header {
            stamp: Time { sec: 3, nanosec: 4 },
            frame_id: "odom".into(),
        },
        polygon: Polygon {
            points: vec![
                Point32 {
                    x: 0.5,
                    y: -0.25,
                    z: 0.0,
                },
                Point32 {
                    x: -1.0,
                    y: 2.0,
                    z: 0.0,
                },
            ],
        },
    };
    let b = cdr(&p);
    let mut w = Vec::new();
    w.extend_from_slice(&3i32.to_le_bytes());
    w.extend_from_slice(&4u32.to_le_bytes());
    w.extend_from_slice(&5u32.to_le_bytes()); // "odom" + NUL
    w.extend_from_slice(b"odom\0");
    w.extend_from_slice(&[0, 0, 0]); // pad to 4 for the sequence length (offset 17 -> 20)
    w.extend_from_slice(&2u32.to_le_bytes());
    for v in [0.5f32, -0.25, 0.0, -1.0, 2.0, 0.0] {
        w.extend_from_slice(&v.to_le_bytes());
    }
    assert_eq!(b, w);
    assert_eq!(back::<PolygonStamped>(&b), p);
}

#[test]
fn covariance_is_a_fixed_array_without_length() {
    let mut o = Odometry::default();
    o.pose.covariance.0[35] = 3.0;
    o.header.frame_id = "odom".into();
    o.child_frame_id = "base".into();
    let b = cdr(&o);
    // header: 8 + 4 + 5 = 17; child: pad to 20, 4 + 5 = 29; pose: pad to 32, 7 f64 + 36 f64
    //         = 32 + 56 + 288 = 376; twist: 6 f64 + 36 f64 = 336 -> 712 bytes.
    assert_eq!(b.len(), 712);
    assert_eq!(&b[376 - 8..376], &3.0f64.to_le_bytes());
    assert_eq!(back::<Odometry>(&b), o);
}

#[test]
fn marker_array_round_trips() {
    let m = Marker {
        ns: "obstacles".into(),
        id: 3,
        r#type: Marker::CYLINDER,
        text: "x".into(),
        ..Default::default()
    };
    let a = MarkerArray {
        markers: vec![m.clone(), m],
    };
    assert_eq!(back::<MarkerArray>(&cdr(&a)), a);
}

#[test]
fn yaw_quaternion_helpers() {
    for yaw in [-3.0, -1.0, 0.0, 0.7, 3.1] {
        let q = interfaces::yaw_to_quaternion(yaw);
        assert!((interfaces::quaternion_to_yaw(&q) - yaw).abs() < 1e-12);
    }
    let t = Time::from_secs_f64(-1.25);
    assert_eq!((t.sec, t.nanosec), (-2, 750_000_000));
    assert!((t.to_secs_f64() + 1.25).abs() < 1e-12);
}
