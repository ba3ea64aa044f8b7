//! Route requests are bounded before the work starts (issue 14, item 3): a goal 1e9 m away, or a
//! route needing more poses than allowed, ends with its Nav2 code and allocates (almost) nothing.
//! A counting global allocator measures the bytes allocated during each request, so a
//! regression to unbounded densification fails here instead of exhausting the machine.

use mecanum_base::MecanumGeometry;
use nmpc_controller::node::{plan_path, NmpcController, PlanSettings, Planner};
use nmpc_controller::route::{plan_route, RouteError, RouteSettings};
use nmpc_controller::{Nmpc, NmpcSettings};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

/// Counts the bytes allocated on every thread (tests in this file run one at a time under
/// `SERIAL`, so the count is the request's).
struct Counting;

static ALLOCATED: AtomicUsize = AtomicUsize::new(0);
static SERIAL: Mutex<()> = Mutex::new(());

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATED.fetch_add(layout.size(), Ordering::Relaxed);
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `alloc` above with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATED.fetch_add(new_size.saturating_sub(layout.size()), Ordering::Relaxed);
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Runs `f` and returns its result with the bytes it allocated.
fn allocated_by<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = ALLOCATED.load(Ordering::SeqCst);
    let out = f();
    (out, ALLOCATED.load(Ordering::SeqCst) - before)
}

const SMALL: usize = 4096;

#[test]
fn a_goal_1e9_m_away_is_refused_without_allocating() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let s = RouteSettings::default();
    let circles = [[1.0, 0.0, 1.0]];
    let (r, bytes) = allocated_by(|| plan_route([0.0, 0.0], [1e9, 0.0], &circles, &s));
    let e = r.expect_err("beyond max_goal_distance_m");
    assert!(matches!(e, RouteError::GoalTooFar { .. }), "{e}");
    assert_eq!(e.code(), 204);
    assert!(bytes < SMALL, "{bytes} bytes allocated");
}

#[test]
fn a_route_beyond_max_poses_is_refused_before_densifying() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    // The distance bound raised: the poses bound still holds (1e8 poses at 0.1 m).
    let s = RouteSettings {
        max_goal_distance_m: 1e12,
        ..RouteSettings::default()
    };
    let (r, bytes) = allocated_by(|| plan_route([0.0, 0.0], [1e7, 0.0], &[], &s));
    let e = r.expect_err("beyond max_poses");
    assert!(matches!(e, RouteError::TooManyPoses { .. }), "{e}");
    assert_eq!(e.code(), 208);
    assert!(bytes < SMALL, "{bytes} bytes allocated");
    // Routes that bend: the bound is checked on the found route's length before its waypoints.
    let wall: Vec<[f64; 3]> = (0..200).map(|k| [5.0, -40.0 + 0.4 * k as f64, 0.2]).collect();
    let few = RouteSettings {
        max_poses: 120,
        ..RouteSettings::default()
    };
    let e = plan_route([0.0, 0.0], [10.0, 0.0], &wall, &few).expect_err("around the wall is long");
    assert!(e.to_string().contains("max_poses = 120"), "{e}");
}

#[test]
fn the_largest_allowed_request_stays_within_its_bound() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let s = RouteSettings::default();
    // 999 m in free space: 9,990 poses of 24 bytes.
    let (r, bytes) = allocated_by(|| plan_route([0.0, 0.0], [999.0, 0.0], &[], &s).and_then(|r| r.poses(0.0, 0.0, &s)));
    let poses = r.expect("within bounds");
    assert_eq!(poses.len(), 9991);
    // (the lower bound shows the counter sees the request's allocations)
    assert!(bytes >= 24 * poses.len(), "{bytes} bytes for {} poses", poses.len());
    assert!(bytes < 24 * s.max_poses, "{bytes} bytes for {} poses", poses.len());
}

#[test]
fn compute_path_to_pose_with_planner_route_answers_204_for_a_far_goal() {
    let _one = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let g = MecanumGeometry::new(0.1, 0.3, 0.2).expect("geometry");
    let mut c = NmpcController::new(Nmpc::new(NmpcSettings::default(), g).expect("nmpc"));
    let settings = PlanSettings::default();
    let circles = [[1.0, 0.0, 1.0]];
    let (r, bytes) = allocated_by(|| {
        plan_path(
            &mut c,
            Planner::Route,
            [0.23, -1.37, 0.0],
            [1e9, 0.0, 0.0],
            &circles,
            &settings,
        )
    });
    let e = r.expect_err("far");
    assert_eq!(e.code(), 204, "{e}");
    assert!(e.to_string().contains("max_goal_distance_m"), "{e}");
    assert!(bytes < SMALL, "{bytes} bytes allocated");
    // A start 0.1 mm inside the footprint keep-out (stopped after a cancel) still plans.
    let start = [1.0 + 1.2 - 1e-4, 0.0, 0.0];
    let plan = plan_path(&mut c, Planner::Route, start, [-2.0, 0.5, 0.0], &circles, &settings).expect("leaves");
    assert!(plan.reaches_goal);
}
