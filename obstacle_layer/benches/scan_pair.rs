//! Benchmark: the obstacle layer's cost per pair of 1080-beam scans (target <= 100 us), on scans
//! ray-cast by the simulator in the paper's corridor, against the naive one-circle-per-point
//! baseline; prints the time ratio and the circle-count ratio.

use criterion::{criterion_group, criterion_main, Criterion};
use mecanum_base::sim_core::{LaserSettings, SimCore};
use obstacle_layer::baseline::one_circle_per_point;
use obstacle_layer::{Circle, LayerSettings, ObstacleLayer, Pose2D, ScanPlacement, ScanView};
use std::hint::black_box;
use std::time::Instant;

struct Pair {
    robot: Pose2D,
    scans: Vec<(String, Pose2D, mecanum_base::sim_core::SimScan)>,
}

fn corridor_pair() -> Pair {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper_corridor.yaml");
    let sc = params::Scenario::load(&path).expect("corridor scenario");
    let lasers: Vec<LaserSettings> = [LaserSettings::front(), LaserSettings::rear()]
        .into_iter()
        .map(|l| LaserSettings { noise_std_m: 0.01, ..l })
        .collect();
    let mut sim = SimCore::from_scenario(&sc, lasers.clone()).expect("sim");
    // a pose between the obstacles and the wall, so both lasers see a lot within d_max
    sim.set_pose(mecanum_base::sim_core::Pose2D::new(2.6, 1.0, 0.3))
        .expect("pose");
    let p = sim.pose();
    let scans = (0..2)
        .map(|i| {
            let m = lasers[i].mount;
            (
                lasers[i].frame_id.clone(),
                Pose2D::new(m.x_m, m.y_m, m.yaw_rad),
                sim.scan(i).expect("scan"),
            )
        })
        .collect();
    Pair {
        robot: Pose2D::new(p.x_m, p.y_m, p.yaw_rad),
        scans,
    }
}

fn views(pair: &Pair, stamp_s: f64) -> Vec<ScanView<'_>> {
    pair.scans
        .iter()
        .map(|(frame, _, s)| ScanView {
            frame_id: frame,
            stamp_s,
            angle_min_rad: s.angle_min_rad,
            angle_increment_rad: s.angle_increment_rad,
            range_min_m: s.range_min_m,
            range_max_m: s.range_max_m,
            ranges_m: &s.ranges_m,
        })
        .collect()
}

/// Where laser `mount` on the robot of `pair` is (as the node looks it up in TF).
fn placement(pair: &Pair, mount: &Pose2D) -> ScanPlacement {
    ScanPlacement {
        sensor: pair.robot.compose(mount),
        base: pair.robot,
    }
}

/// One update of the layer: both scans then the published set.
fn layer_pair(layer: &mut ObstacleLayer, pair: &Pair, t: f64) -> usize {
    for (v, (_, mount, _)) in views(pair, t).iter().zip(&pair.scans) {
        layer.process_scan(v, placement(pair, mount)).expect("scan");
    }
    layer.obstacles(t, pair.robot).circles.len()
}

fn naive_pair(pair: &Pair, settings: &LayerSettings, out: &mut Vec<Circle>) -> usize {
    out.clear();
    for (v, (_, mount, _)) in views(pair, 0.0).iter().zip(&pair.scans) {
        one_circle_per_point(v, placement(pair, mount), settings, out);
    }
    out.len()
}

fn bench(c: &mut Criterion) {
    let pair = corridor_pair();
    let settings = LayerSettings {
        d_max_m: 3.0,
        ..Default::default()
    };
    let mut layer = ObstacleLayer::new(settings).expect("settings");
    let mut out = Vec::new();
    let mut t = 0.0;
    c.bench_function("obstacle_layer/scan_pair_1080", |b| {
        b.iter(|| {
            t += 0.025;
            black_box(layer_pair(&mut layer, black_box(&pair), t))
        })
    });
    c.bench_function("naive_one_circle_per_point/scan_pair_1080", |b| {
        b.iter(|| black_box(naive_pair(black_box(&pair), &settings, &mut out)))
    });

    // the ratios, timed here the same way for both
    let n = 2000;
    let mut layer = ObstacleLayer::new(settings).expect("settings");
    let t0 = Instant::now();
    let mut ours = 0;
    for i in 0..n {
        ours = layer_pair(&mut layer, &pair, i as f64 * 0.025);
    }
    let t_ours = t0.elapsed().as_secs_f64() / n as f64;
    let t0 = Instant::now();
    let mut naive = 0;
    for _ in 0..n {
        naive = naive_pair(&pair, &settings, &mut out);
    }
    let t_naive = t0.elapsed().as_secs_f64() / n as f64;
    println!(
        "scan pair (2 x 1080 beams, corridor, d_max {} m, R {} m): layer {:.1} us -> {} circles; \
         naive one-circle-per-point {:.1} us -> {} circles; time ratio layer/naive {:.2}, \
         circle ratio naive/layer {:.1}x; target <= 100 us: {}",
        settings.d_max_m,
        settings.safety_radius_m,
        t_ours * 1e6,
        ours,
        t_naive * 1e6,
        naive,
        t_ours / t_naive,
        naive as f64 / ours.max(1) as f64,
        if t_ours <= 100e-6 { "met" } else { "MISSED" }
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
