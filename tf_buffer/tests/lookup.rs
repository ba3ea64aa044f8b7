//! What the buffer promises, case by case: chains through the common ancestor, interpolation,
//! "latest" as tf2 means it, `transform_tolerance`, every typed error with what it names, the
//! refusals of `set_transform`, frame-name handling and the debug dumps.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use std::f64::consts::FRAC_PI_2;
use tf_buffer::nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use tf_buffer::{
    planar, ExtrapolationDirection, FrameRole, InvalidArgument, LookupOptions, RawTransform, ServedAction,
    SetTransformError, Stored, TfBuffer, TfBufferSettings, TfError, TfErrorKind, Time,
};

fn t(s: f64) -> Time {
    Time::from_secs_f64(s).unwrap()
}

fn close(a: &Isometry3<f64>, b: &Isometry3<f64>) -> bool {
    (a.translation.vector - b.translation.vector).norm() < 1e-9 && a.rotation.angle_to(&b.rotation) < 1e-9
}

/// map -(static)-> odom -> base_link -(static)-> laser, and base_link -(static)-> camera;
/// odom -> base_link at 1, 2 and 3 s.
fn robot() -> TfBuffer {
    let mut tf = TfBuffer::default();
    tf.set_transform("map", "odom", t(0.0), planar(10.0, 0.0, FRAC_PI_2), "loc", true)
        .unwrap();
    for (s, x) in [(1.0, 0.0), (2.0, 1.0), (3.0, 3.0)] {
        tf.set_transform("odom", "base_link", t(s), planar(x, 0.0, 0.0), "odom", false)
            .unwrap();
    }
    tf.set_transform("base_link", "laser", t(0.0), planar(0.2, 0.0, 0.0), "rsp", true)
        .unwrap();
    tf.set_transform("base_link", "camera", t(0.0), planar(0.0, 0.1, 0.0), "rsp", true)
        .unwrap();
    tf
}

#[test]
fn a_chain_composes_through_the_common_ancestor_in_both_directions() {
    let tf = robot();
    let m = tf.lookup_transform("map", "laser", t(2.0)).unwrap();
    // laser at x = 1 + 0.2 in odom, odom rotated 90 degrees at (10, 0) in map
    assert!(close(&m.transform, &planar(10.0, 1.2, FRAC_PI_2)), "{:?}", m.transform);
    assert_eq!(m.stamp, t(2.0));
    assert_eq!(m.held_s, 0.0);
    // a laser point 1 m ahead of the laser, in map
    let p = m.transform * Point3::new(1.0, 0.0, 0.0);
    assert!((p - Point3::new(10.0, 2.2, 0.0)).norm() < 1e-9);
    let back = tf.lookup_transform("laser", "map", t(2.0)).unwrap();
    assert!(close(&(back.transform * m.transform), &Isometry3::identity()));
    // siblings: through base_link only (no dynamic edge involved, any time works)
    let s = tf.lookup_transform("camera", "laser", t(99.0)).unwrap();
    assert!(close(&s.transform, &planar(0.2, -0.1, 0.0)));
    // the same frame is the identity, at the time asked, even when nobody published it
    let id = tf.lookup_transform("nowhere", "nowhere", t(5.0)).unwrap();
    assert!(close(&id.transform, &Isometry3::identity()) && id.stamp == t(5.0));
}

#[test]
fn dynamic_edges_are_interpolated_linearly_and_by_slerp() {
    let mut tf = TfBuffer::default();
    let a = Isometry3::from_parts(Translation3::new(0.0, 0.0, 1.0), UnitQuaternion::identity());
    let b = Isometry3::from_parts(
        Translation3::new(2.0, 4.0, 1.0),
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 1.0),
    );
    tf.set_transform("odom", "base_link", t(10.0), a, "x", false).unwrap();
    tf.set_transform("odom", "base_link", t(11.0), b, "x", false).unwrap();
    let q = tf.lookup_transform("odom", "base_link", t(10.25)).unwrap().transform;
    assert!((q.translation.vector - Vector3::new(0.5, 1.0, 1.0)).norm() < 1e-9);
    let expected = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 0.25);
    assert!(q.rotation.angle_to(&expected) < 1e-9);
    assert!(close(
        &tf.lookup_transform("odom", "base_link", t(10.0)).unwrap().transform,
        &a
    ));
    assert!(close(
        &tf.lookup_transform("odom", "base_link", t(11.0)).unwrap().transform,
        &b
    ));
}

#[test]
fn latest_is_the_newest_time_the_whole_chain_has_data_for() {
    let mut tf = robot();
    // odom -> base_link is newest at 3 s; the static edges do not limit it
    let l = tf.lookup_transform("map", "laser", Time::LATEST).unwrap();
    assert_eq!(l.stamp, t(3.0));
    assert!(close(&l.transform, &planar(10.0, 3.2, FRAC_PI_2)));
    // a second dynamic edge newest at 2.5 s limits the chain to 2.5 s
    tf.set_transform("laser", "spinner", t(1.5), planar(0.0, 0.0, 0.0), "x", false)
        .unwrap();
    tf.set_transform("laser", "spinner", t(2.5), planar(0.0, 0.0, 1.0), "x", false)
        .unwrap();
    let l = tf.lookup_transform("map", "spinner", Time::LATEST).unwrap();
    assert_eq!(l.stamp, t(2.5));
    assert_eq!(tf.latest_common_time("spinner", "map").unwrap(), t(2.5));
    // base_link at 2.5 s is x = 2 (between 1 at 2 s and 3 at 3 s)
    assert!(close(&l.transform, &planar(10.0, 2.2, FRAC_PI_2 + 1.0)));
    // all-static chain: stamp zero, as tf2
    assert_eq!(
        tf.lookup_transform("laser", "camera", Time::LATEST).unwrap().stamp,
        Time::LATEST
    );
    // one frame: its newest stamp
    assert_eq!(tf.latest_common_time("base_link", "base_link").unwrap(), t(3.0));
}

#[test]
fn extrapolation_errors_say_the_direction_the_time_and_the_range_held() {
    let tf = robot();
    let e = tf.lookup_transform("map", "laser", t(3.5)).unwrap_err();
    assert_eq!(e.kind(), TfErrorKind::Extrapolation);
    let TfError::Extrapolation(x) = &e else { panic!("{e}") };
    assert_eq!(x.direction, ExtrapolationDirection::Future);
    assert_eq!((x.requested, x.earliest, x.latest), (t(3.5), t(1.0), t(3.0)));
    assert_eq!((x.parent.as_str(), x.child.as_str()), ("odom", "base_link"));
    assert_eq!(
        e.to_string(),
        "lookup would require extrapolation into the future: requested time 3.500000000 s, but edge \
         `odom` -> `base_link` has data for [1.000000000, 3.000000000] s"
    );
    let TfError::Extrapolation(x) = tf.lookup_transform("laser", "odom", t(0.5)).unwrap_err() else {
        panic!()
    };
    assert_eq!(x.direction, ExtrapolationDirection::Past);
    // a chain that stops at an edge without data is an extrapolation, not a disconnection
    assert_eq!(
        tf.lookup_transform("odom", "camera", t(7.0)).unwrap_err().kind(),
        TfErrorKind::Extrapolation
    );
}

#[test]
fn transform_tolerance_holds_each_stale_edge_up_to_the_tolerance_and_no_further() {
    let mut tf = TfBuffer::default();
    // a localizer at 2 Hz, odometry at 50 Hz
    tf.set_transform("map", "odom", t(9.5), planar(1.0, 0.0, 0.0), "amcl", false)
        .unwrap();
    tf.set_transform("map", "odom", t(10.0), planar(2.0, 0.0, 0.0), "amcl", false)
        .unwrap();
    for k in 0..=15 {
        let s = 10.0 + 0.02 * k as f64;
        tf.set_transform("odom", "base_link", t(s), planar(s, 0.0, 0.0), "odom", false)
            .unwrap();
    }
    let now = t(10.29);
    let exact = tf.lookup_transform("map", "base_link", now).unwrap_err();
    assert_eq!(exact.kind(), TfErrorKind::Extrapolation);
    let tol = LookupOptions::with_tolerance(0.3);
    let r = tf.lookup_transform_with("map", "base_link", now, &tol).unwrap();
    // odom -> base_link (10.00..=10.30 s) is interpolated at 10.29 s; map -> odom is held at
    // its newest sample, 10.0 s, 0.29 s behind

    assert!(close(&r.transform, &planar(2.0 + 10.29, 0.0, 0.0)), "{:?}", r.transform);
    assert_eq!(r.stamp, now);
    assert!((r.held_s - 0.29).abs() < 1e-9, "{}", r.held_s);
    assert!(tf.can_transform_with("map", "base_link", now, &tol));
    // beyond the tolerance: refused
    assert!(!tf.can_transform_with("map", "base_link", t(10.31), &tol));
    // the past is never helped
    assert!(!tf.can_transform_with("map", "base_link", t(9.9), &LookupOptions::with_tolerance(100.0)));
    // a tolerance that is no duration is an invalid argument
    for bad in [-0.1, f64::NAN, f64::INFINITY] {
        let e = tf.lookup_transform_with("map", "base_link", now, &LookupOptions::with_tolerance(bad));
        assert!(
            matches!(e, Err(TfError::InvalidArgument(InvalidArgument::BadTolerance { .. }))),
            "{bad}"
        );
    }
}

#[test]
fn unknown_frames_and_disconnected_trees_are_named() {
    let mut tf = robot();
    let e = tf.lookup_transform("map", "base_lnk", t(2.0)).unwrap_err();
    assert_eq!(e.kind(), TfErrorKind::Lookup);
    assert_eq!(
        e.to_string(),
        "frame `base_lnk` (the source frame) does not exist in the TF tree"
    );
    let e = tf.lookup_transform("earth", "map", t(2.0)).unwrap_err();
    assert!(matches!(&e, TfError::UnknownFrame { frame, role: FrameRole::Target } if frame == "earth"));
    tf.set_transform("world", "drone", t(2.0), planar(0.0, 0.0, 0.0), "x", false)
        .unwrap();
    let e = tf.lookup_transform("drone", "laser", t(2.0)).unwrap_err();
    assert_eq!(e.kind(), TfErrorKind::Connectivity);
    assert_eq!(
        e.to_string(),
        "`drone` and `laser` are not connected: they are in two unconnected TF trees (roots `world` and `map`)"
    );
    let e = tf.lookup_transform("", "laser", t(2.0)).unwrap_err();
    assert_eq!(
        e,
        TfError::InvalidArgument(InvalidArgument::EmptyFrame {
            role: FrameRole::Target
        })
    );
    assert_eq!(e.kind(), TfErrorKind::InvalidArgument);
}

#[test]
fn every_tf_error_ends_a_goal_with_the_actions_tf_error_code() {
    let tf = robot();
    let errors = [
        tf.lookup_transform("map", "nope", t(2.0)).unwrap_err(),
        tf.lookup_transform("map", "laser", t(9.0)).unwrap_err(),
        tf.lookup_transform("/", "laser", t(2.0)).unwrap_err(),
    ];
    for e in &errors {
        assert_eq!(e.error_code(ServedAction::NavigateToPose), 9002);
        assert_eq!(e.error_code(ServedAction::NavigateThroughPoses), 9102);
        assert_eq!(e.error_code(ServedAction::ComputePathToPose), 202);
        assert_eq!(e.error_code(ServedAction::ReachPose), 9205);
    }
}

/// The code table is a copy of the interface definitions; read them to keep it one.
#[test]
fn the_code_table_matches_the_interface_definitions() {
    let nav2 = include_str!("../../interfaces/src/nav2_msgs.rs");
    let reach = include_str!("../../omninav_msgs/action/ReachPose.action");
    let in_impl = |ty: &str| -> u16 {
        let block = nav2
            .split(&format!("impl {ty} {{"))
            .nth(1)
            .unwrap_or_else(|| panic!("impl {ty}"));
        let block = block.split("\n}").next().unwrap();
        let line = block
            .lines()
            .find(|l| l.contains("const TF_ERROR"))
            .unwrap_or_else(|| panic!("{ty}"));
        line.split('=')
            .nth(1)
            .unwrap()
            .trim()
            .trim_end_matches(';')
            .parse()
            .unwrap()
    };
    assert_eq!(
        ServedAction::NavigateToPose.tf_error_code(),
        in_impl("NavigateToPoseResult")
    );
    assert_eq!(
        ServedAction::NavigateThroughPoses.tf_error_code(),
        in_impl("NavigateThroughPosesResult")
    );
    assert_eq!(
        ServedAction::ComputePathToPose.tf_error_code(),
        in_impl("ComputePathToPoseResult")
    );
    let line = reach.lines().find(|l| l.starts_with("uint16 TF_ERROR=")).unwrap();
    let code: u16 = line["uint16 TF_ERROR=".len()..]
        .split_whitespace()
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(ServedAction::ReachPose.tf_error_code(), code);
}

#[test]
fn set_transform_refuses_bad_input_and_leaves_the_buffer_unchanged() {
    let mut tf = robot();
    let before = tf.frames_as_yaml(None);
    let ident = planar(0.0, 0.0, 0.0);
    let cases: Vec<(SetTransformError, &str)> = vec![
        (
            tf.set_transform("a", "a", t(1.0), ident, "x", false).unwrap_err(),
            "transform from `a` to itself refused: parent and child are the same frame",
        ),
        (
            tf.set_transform("odom", "/", t(1.0), ident, "x", false).unwrap_err(),
            "the child frame name is empty",
        ),
        (
            tf.set_transform(
                "odom",
                "x",
                t(1.0),
                RawTransform::new([0.0, f64::NAN, 0.0], [0.0, 0.0, 0.0, 1.0]),
                "x",
                false,
            )
            .unwrap_err(),
            "transform `odom` -> `x` refused: NaN or infinity in its translation or rotation",
        ),
        (
            tf.set_transform("odom", "x", t(1.0), RawTransform::new([0.0; 3], [0.0; 4]), "x", false)
                .unwrap_err(),
            "transform `odom` -> `x` refused: its rotation quaternion has length 0e0 (zero)",
        ),
        (
            tf.set_transform("odom", "base_link", t(3.0 - 10.001), ident, "x", false)
                .unwrap_err(),
            "transform `odom` -> `base_link` at -7.001000000 s ignored: older than the history kept for this \
             edge (from -7.000000000 s; cache_time_s)",
        ),
        (
            tf.set_transform("laser", "odom", t(4.0), ident, "x", true).unwrap_err(),
            "transform `laser` -> `odom` ignored: `odom` is already an ancestor of `laser`, the TF tree would loop",
        ),
    ];
    for (e, msg) in &cases {
        assert_eq!(e.to_string(), *msg);
    }
    assert_eq!(tf.frames_as_yaml(None), before);
    assert!(!tf.frame_exists("x") && !tf.frame_exists("a"));
    // a finite non-unit quaternion is normalised
    tf.set_transform(
        "odom",
        "scaled",
        t(1.0),
        RawTransform::new([0.0; 3], [0.0, 0.0, 3.0, 3.0]),
        "x",
        true,
    )
    .unwrap();
    let yaw = tf.lookup_transform("odom", "scaled", t(1.0)).unwrap().xy_yaw().2;
    assert!((yaw - FRAC_PI_2).abs() < 1e-12);
}

#[test]
fn the_frame_limit_refuses_new_frames_only() {
    let settings = TfBufferSettings {
        max_frames: 3,
        ..Default::default()
    };
    let mut tf = TfBuffer::new(settings).unwrap();
    let ident = planar(0.0, 0.0, 0.0);
    tf.set_transform("a", "b", t(1.0), ident, "x", false).unwrap();
    tf.set_transform("b", "c", t(1.0), ident, "x", false).unwrap();
    let e = tf.set_transform("c", "d", t(1.0), ident, "x", false).unwrap_err();
    assert!(matches!(e, SetTransformError::TooManyFrames { limit: 3, .. }), "{e}");
    tf.set_transform("b", "c", t(2.0), ident, "x", false).unwrap();
    assert!(TfBuffer::new(TfBufferSettings {
        cache_time_s: f64::NAN,
        ..Default::default()
    })
    .unwrap_err()
    .to_string()
    .contains("`cache_time_s` = NaN"));
}

#[test]
fn history_is_pruned_to_cache_time_and_out_of_order_samples_are_ordered() {
    let settings = TfBufferSettings {
        cache_time_s: 1.0,
        ..Default::default()
    };
    let mut in_order = TfBuffer::new(settings).unwrap();
    let mut shuffled = TfBuffer::new(settings).unwrap();
    let stamps: Vec<f64> = (0..=30).map(|k| 0.1 * k as f64).collect();
    for s in &stamps {
        in_order
            .set_transform("odom", "base", t(*s), planar(*s, -*s, *s), "x", false)
            .unwrap();
    }
    // late samples arrive after newer ones, but within the cache
    for chunk in stamps.chunks(3) {
        for s in chunk.iter().rev() {
            shuffled
                .set_transform("odom", "base", t(*s), planar(*s, -*s, *s), "x", false)
                .unwrap();
        }
    }
    for q in [2.0, 2.05, 2.5, 2.97, 3.0] {
        let a = in_order.lookup_transform("odom", "base", t(q)).unwrap();
        let b = shuffled.lookup_transform("odom", "base", t(q)).unwrap();
        assert!(close(&a.transform, &b.transform), "{q}");
    }
    // newest 3.0 s, cache 1 s: 1.9 s is gone
    let e = in_order.lookup_transform("odom", "base", t(1.9)).unwrap_err();
    let TfError::Extrapolation(x) = e else { panic!("{e}") };
    assert_eq!((x.direction, x.earliest), (ExtrapolationDirection::Past, t(2.0)));
    assert!(in_order.frames_as_yaml(None).contains("  samples: 11\n"));
}

#[test]
fn a_child_may_change_parent_over_time() {
    let mut tf = TfBuffer::default();
    let ident = planar(0.0, 0.0, 0.0);
    tf.set_transform("world", "table", t(0.0), planar(5.0, 0.0, 0.0), "x", true)
        .unwrap();
    tf.set_transform("world", "gripper", t(0.0), planar(1.0, 0.0, 0.0), "x", true)
        .unwrap();
    // the cup sits on the table, then is carried by the gripper
    tf.set_transform("table", "cup", t(1.0), ident, "x", false).unwrap();
    tf.set_transform("table", "cup", t(2.0), ident, "x", false).unwrap();
    tf.set_transform("gripper", "cup", t(3.0), ident, "x", false).unwrap();
    let x_at = |s| {
        tf.lookup_transform("world", "cup", t(s))
            .unwrap()
            .transform
            .translation
            .x
    };
    assert_eq!(x_at(1.5), 5.0);
    // between samples of different parents the older one answers (tf2)
    assert_eq!(x_at(2.5), 5.0);
    assert_eq!(x_at(3.0), 1.0);
    assert_eq!(tf.parent_of("cup", t(1.5)).unwrap(), Some("table"));
    assert_eq!(tf.parent_of("cup", t(3.0)).unwrap(), Some("gripper"));
    assert_eq!(tf.parent_of("world", t(3.0)).unwrap(), None);
}

#[test]
fn the_buffer_can_be_shared_between_threads() {
    fn shareable<T: Send + Sync>() {}
    shareable::<TfBuffer>();
}

#[test]
fn a_leading_slash_is_stripped_and_reported_once() {
    let mut tf = TfBuffer::default();
    assert_eq!(tf.take_leading_slash_warning(), None);
    tf.set_transform("/odom", "base_link", t(1.0), planar(1.0, 0.0, 0.0), "x", false)
        .unwrap();
    assert!(tf.frame_exists("odom") && tf.frame_exists("/odom"));
    assert!(tf.can_transform("odom", "/base_link", t(1.0)));
    assert_eq!(tf.take_leading_slash_warning(), Some("/odom"));
    assert_eq!(tf.take_leading_slash_warning(), None);
    assert_eq!(tf.frame_names().collect::<Vec<_>>(), ["odom", "base_link"]);
}

#[test]
fn the_newest_input_decides_an_edges_kind_and_says_so() {
    let mut tf = robot();
    let stored = tf.set_transform("base_link", "laser", t(4.0), planar(0.5, 0.0, 0.0), "driver", false);
    assert_eq!(stored, Ok(Stored::KindChanged { now_static: false }));
    // dynamic now: only its one sample is valid
    assert!(tf.can_transform("base_link", "laser", t(4.0)));
    assert!(!tf.can_transform("base_link", "laser", t(3.0)));
    assert_eq!(
        tf.set_transform("base_link", "laser", t(4.0), planar(0.6, 0.0, 0.0), "driver", false),
        Ok(Stored::ReplacedStamp)
    );
    assert_eq!(
        tf.lookup_transform("base_link", "laser", t(4.0))
            .unwrap()
            .transform
            .translation
            .x,
        0.6
    );
    let stored = tf.set_transform("base_link", "laser", t(0.0), planar(0.2, 0.0, 0.0), "rsp", true);
    assert_eq!(stored, Ok(Stored::KindChanged { now_static: true }));
    assert!(tf.can_transform("base_link", "laser", t(3.0)));
    assert_eq!(
        tf.set_transform("base_link", "laser", t(0.0), planar(0.2, 0.0, 0.0), "rsp", true),
        Ok(Stored::Added)
    );
}

#[test]
fn static_edges_hold_at_every_time_and_are_replaced_by_a_new_static() {
    let mut tf = TfBuffer::default();
    tf.set_transform("base_link", "laser", t(50.0), planar(0.1, 0.0, 0.0), "rsp", true)
        .unwrap();
    assert!(tf.can_transform("base_link", "laser", t(0.001)));
    assert!(tf.can_transform("base_link", "laser", t(1e6)));
    tf.set_transform("base_link", "laser", t(60.0), planar(0.3, 0.0, 0.0), "rsp", true)
        .unwrap();
    let x = tf
        .lookup_transform("base_link", "laser", t(1.0))
        .unwrap()
        .transform
        .translation
        .x;
    assert_eq!(x, 0.3);
}

#[test]
fn clear_forgets_the_data_but_not_the_names() {
    let mut tf = robot();
    tf.clear();
    assert!(tf.frame_exists("laser"));
    let e = tf.lookup_transform("map", "laser", Time::LATEST).unwrap_err();
    assert_eq!(e.kind(), TfErrorKind::Connectivity, "{e}");
    assert_eq!(tf.all_frames_as_string(), "");
}

#[test]
fn the_dumps_list_every_edge_with_its_parent_and_history() {
    let tf = robot();
    assert_eq!(
        tf.all_frames_as_string(),
        "Frame base_link exists with parent odom.\nFrame camera exists with parent base_link.\n\
         Frame laser exists with parent base_link.\nFrame odom exists with parent map.\n"
    );
    let yaml = tf.frames_as_yaml(Some(t(3.5)));
    let base = "'base_link':\n  parent: 'odom'\n  broadcaster: 'odom'\n  static: false\n  rate_hz: 1.000\n  \
                most_recent_transform: 3.000000000\n  oldest_transform: 1.000000000\n  buffer_length_s: 2.000\n  \
                samples: 3\n  transform_delay_s: 0.500\n";
    assert!(yaml.starts_with(base), "{yaml}");
    assert!(
        yaml.contains("'odom':\n  parent: 'map'\n  broadcaster: 'loc'\n  static: true\n"),
        "{yaml}"
    );
    // names a peer chose stay one YAML scalar
    let mut odd = TfBuffer::default();
    odd.set_transform("a: b", "it's", t(1.0), planar(0.0, 0.0, 0.0), "x", true)
        .unwrap();
    assert!(odd.frames_as_yaml(None).starts_with("'it''s':\n  parent: 'a: b'\n"));
    assert_eq!(TfBuffer::default().frames_as_yaml(None), "{}\n");
}
