//! Criterion benches of one NMPC solve (one control step, warm-started, mid-trajectory) for the
//! horizon N in {10, 20, 35, 50} and the number of known circles in {1, 49, 200}, so the growth
//! of the cost with N and with obstacles is visible.
//!
//! Set-up: the corridor scenario (`scenarios/paper_corridor.yaml`, its robot and weights, the
//! controller's default mode, converged SQP). Circle sets: 1 = the obstacle nearest the start
//! (`obstacles[1]`); 49 = every circle of the file (3 obstacles + 46 wall circles, the paper's
//! set-up); 200 = the 3 obstacles + the same walls sampled as 197 circles of radius 0.2 m.
//! "Mid-trajectory, warm": the closed loop (plant = the prediction model) is run untimed for
//! `WARM_STEPS` steps from the start, then the next `WINDOW_STEPS` control steps are timed one by
//! one, each warm-started from the previous step as in the real loop; then the loop is rewound.
//! A sample is thus the mean over states 2 s to 8 s into the run, before the corridor's stall.
//!
//! Group `one_solve` uses the controller's default mode (converged SQP, as `omninav sim`); group
//! `one_qp_rti` the real-time-iteration mode (exactly one QP per step), which isolates the cost of
//! one QP from the number of SQP iterations. Before each bench a line on stderr gives the mean
//! SQP iterations, interior-point iterations and circles kept (after the reach filter) per step of
//! the window.
//!
//! Run: `cargo bench -p nmpc_controller --bench solve -- --warm-up-time 1 --measurement-time 3`

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use mecanum_base::MecanumGeometry;
use nmpc_controller::{plant_step, Circle, Nmpc, NmpcSettings, Obstacles, SqpMode, StepResult};
use params::scenario::Scenario;
use std::hint::black_box;
use std::path::Path;
use std::time::{Duration, Instant};

const HORIZONS: [usize; 4] = [10, 20, 35, 50];
const CIRCLES: [usize; 3] = [1, 49, 200];
const WARM_STEPS: usize = 10;
const WINDOW_STEPS: usize = 30;

fn corridor() -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/paper_corridor.yaml");
    Scenario::load(&path).expect("the shipped corridor scenario loads")
}

/// The circle set of a bench (see the module docs).
fn circles(s: &Scenario, count: usize) -> Obstacles {
    let rows: Vec<[f64; 3]> = match count {
        1 => vec![s.obstacles[1]],
        49 => s.all_circles(),
        _ => {
            // The walls (a rectangle) as `count - 3` evenly spaced circles of radius 0.2 m.
            let walls = count - s.obstacles.len();
            let lengths: Vec<f64> = s.walls.iter().map(|w| (w[2] - w[0]).hypot(w[3] - w[1])).collect();
            let perimeter: f64 = lengths.iter().sum();
            let mut rows = s.obstacles.clone();
            for i in 0..walls {
                let mut d = perimeter * i as f64 / walls as f64;
                for (w, len) in s.walls.iter().zip(&lengths) {
                    if d <= *len {
                        let a = d / len;
                        rows.push([w[0] + a * (w[2] - w[0]), w[1] + a * (w[3] - w[1]), 0.2]);
                        break;
                    }
                    d -= len;
                }
            }
            rows
        }
    };
    assert_eq!(rows.len(), count);
    Obstacles {
        circles: rows
            .iter()
            .map(|c| Circle {
                x_m: c[0],
                y_m: c[1],
                radius_m: c[2],
            })
            .collect(),
        points: Vec::new(),
    }
}

/// The closed loop, stepped one timed control step at a time.
struct Loop {
    nmpc: Nmpc,
    settings: NmpcSettings,
    geometry: MecanumGeometry,
    start: [f64; 3],
    goal: [f64; 3],
    obstacles: Obstacles,
    state: [f64; 3],
    k: usize,
}

impl Loop {
    fn new(s: &Scenario, horizon: usize, mode: SqpMode, obstacles: Obstacles) -> Self {
        let geometry = MecanumGeometry::new(s.robot.r, s.robot.lx, s.robot.ly).expect("geometry");
        let settings = NmpcSettings {
            horizon,
            mode,
            ..NmpcSettings::from_scenario(s)
        };
        let nmpc = Nmpc::new(settings.clone(), geometry).expect("settings");
        let mut l = Self {
            nmpc,
            settings,
            geometry,
            start: s.start,
            goal: s.goal,
            obstacles,
            state: s.start,
            k: 0,
        };
        l.rewind();
        l
    }

    fn advance(&mut self) -> (Duration, StepResult) {
        let t0 = Instant::now();
        let r = black_box(self.nmpc.step(black_box(self.state), self.goal, &self.obstacles));
        let elapsed = t0.elapsed();
        assert!(r.status.has_plan(), "bench step failed: {:?}", r.status);
        self.state = plant_step(
            &self.geometry,
            self.settings.integrator,
            self.settings.dt_s,
            &self.state,
            &r.command_rad_s,
        );
        self.k += 1;
        (elapsed, r)
    }

    fn rewind(&mut self) {
        self.nmpc.reset();
        self.state = self.start;
        self.k = 0;
        for _ in 0..WARM_STEPS {
            self.advance();
        }
    }

    fn next_result(&mut self) -> StepResult {
        if self.k >= WARM_STEPS + WINDOW_STEPS {
            self.rewind();
        }
        self.advance().1
    }

    fn timed(&mut self) -> Duration {
        if self.k >= WARM_STEPS + WINDOW_STEPS {
            self.rewind();
        }
        self.advance().0
    }

    /// Mean SQP iterations, interior-point iterations and circles kept over one window.
    fn profile(&mut self) -> (f64, f64, f64) {
        self.rewind();
        let rs: Vec<StepResult> = (0..WINDOW_STEPS).map(|_| self.next_result()).collect();
        self.rewind();
        let mean = |f: &dyn Fn(&StepResult) -> f64| rs.iter().map(f).sum::<f64>() / rs.len() as f64;
        (
            mean(&|r| r.sqp_iterations as f64),
            mean(&|r| f64::from(r.qp_iterations)),
            mean(&|r| r.obstacles_considered as f64),
        )
    }
}

fn grid(c: &mut Criterion, group_name: &str, mode: SqpMode) {
    let s = corridor();
    let mut group = c.benchmark_group(group_name);
    for &count in &CIRCLES {
        for &n in &HORIZONS {
            let mut lp = Loop::new(&s, n, mode, circles(&s, count));
            let (sqp, ipm, kept) = lp.profile();
            eprintln!(
                "{group_name}/circles_{count}/{n}: per step {sqp:.2} SQP iterations, {ipm:.1} IPM iterations, {kept:.1} circles kept"
            );
            group.bench_with_input(BenchmarkId::new(format!("circles_{count}"), n), &n, |b, _| {
                b.iter_custom(|iters| (0..iters).map(|_| lp.timed()).sum())
            });
        }
    }
    group.finish();
}

fn one_solve(c: &mut Criterion) {
    grid(c, "one_solve", SqpMode::Converged);
}

fn one_qp_rti(c: &mut Criterion) {
    grid(c, "one_qp_rti", SqpMode::RealTimeIteration);
}

criterion_group!(benches, one_solve, one_qp_rti);
criterion_main!(benches);
