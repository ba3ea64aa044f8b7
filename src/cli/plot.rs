//! `omninav sim --plot`: one SVG with the trajectory among the obstacles, start and goal (the
//! paper's Figures 6a/7a), and the body velocities and wheel speeds over time (Figures 6b, 6d).

use super::sim_report::StepRecord;
use anyhow::Context;
use mecanum_base::MecanumGeometry;
use params::scenario::Scenario;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

const OBSTACLE: RGBColor = RGBColor(150, 150, 150);
const WALL: RGBColor = RGBColor(110, 80, 50);
const PATH: RGBColor = RGBColor(20, 90, 200);
const START: RGBColor = RGBColor(0, 150, 60);
const GOAL: RGBColor = RGBColor(210, 30, 30);
const WHEELS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
];

/// Everything the figure shows.
pub struct PlotInput<'a> {
    /// The scenario run.
    pub scenario: &'a Scenario,
    /// Horizon used (for the title).
    pub horizon: usize,
    /// Every control step.
    pub steps: &'a [StepRecord],
    /// The state after the last step.
    pub final_state: [f64; 3],
    /// The base (for body velocities from wheel speeds).
    pub geometry: MecanumGeometry,
    /// One-line outcome for the title ("reached in 28.0 s", "stalled at t = 14 s").
    pub outcome: String,
}

/// Writes the figure to `path` (SVG).
pub fn write_svg(path: &Path, input: &PlotInput<'_>) -> anyhow::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let root = SVGBackend::new(path, (1500, 820)).into_drawing_area();
    draw(&root, input).map_err(|e| anyhow::anyhow!("drawing {}: {e}", path.display()))?;
    root.present()
        .map_err(|e| anyhow::anyhow!("writing {}: {e}", path.display()))?;
    Ok(())
}

type DrawResult = Result<(), Box<dyn std::error::Error>>;

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, input: &PlotInput<'_>) -> DrawResult
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let sc = input.scenario;
    let title = format!("omninav sim: {} (N = {}), {}", sc.name, input.horizon, input.outcome);
    let root = root.titled(&title, ("sans-serif", 22))?;
    let (left, right) = root.split_horizontally(760);
    let (top, bottom) = right.split_vertically(390);
    trajectory(&left, input)?;
    velocities(&top, input)?;
    wheel_speeds(&bottom, input)?;
    Ok(())
}

/// Points of a circle in data coordinates.
fn circle_points(cx: f64, cy: f64, r: f64, n: usize) -> Vec<(f64, f64)> {
    (0..=n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            (cx + r * a.cos(), cy + r * a.sin())
        })
        .collect()
}

fn trajectory<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, input: &PlotInput<'_>) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let sc = input.scenario;
    let rr = sc.robot.radius;
    let mut path: Vec<(f64, f64)> = input.steps.iter().map(|s| (s.state[0], s.state[1])).collect();
    path.push((input.final_state[0], input.final_state[1]));

    // Bounds: everything drawn, then widened so one metre is as long on both axes.
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    let mut grow = |x: f64, y: f64, r: f64| {
        x0 = x0.min(x - r);
        x1 = x1.max(x + r);
        y0 = y0.min(y - r);
        y1 = y1.max(y + r);
    };
    for c in sc.all_circles() {
        grow(c[0], c[1], c[2]);
    }
    for w in &sc.walls {
        grow(w[0], w[1], 0.0);
        grow(w[2], w[3], 0.0);
    }
    for &(x, y) in &path {
        grow(x, y, rr);
    }
    grow(sc.goal[0], sc.goal[1], rr);
    let pad = 0.05 * (x1 - x0).max(y1 - y0).max(0.5);
    let (mut x0, mut x1, mut y0, mut y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
    let (label_x, label_y, margin) = (45u32, 55u32, 15u32);
    let (w_px, h_px) = area.dim_in_pixel();
    let plot_w = f64::from(w_px.saturating_sub(label_y + 2 * margin).max(1));
    let plot_h = f64::from(h_px.saturating_sub(label_x + 2 * margin + 30).max(1));
    let scale = ((x1 - x0) / plot_w).max((y1 - y0) / plot_h); // m per pixel
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    (x0, x1) = (cx - 0.5 * scale * plot_w, cx + 0.5 * scale * plot_w);
    (y0, y1) = (cy - 0.5 * scale * plot_h, cy + 0.5 * scale * plot_h);

    let mut chart = ChartBuilder::on(area)
        .caption("trajectory (Fig. 6a/7a)", ("sans-serif", 18))
        .margin(margin)
        .x_label_area_size(label_x)
        .y_label_area_size(label_y)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc("x (m)")
        .y_desc("y (m)")
        .light_line_style(WHITE.mix(0.0))
        .draw()?;

    for (i, c) in sc.obstacles.iter().enumerate() {
        let pts = circle_points(c[0], c[1], c[2], 96);
        let s = chart.draw_series(std::iter::once(Polygon::new(pts.clone(), OBSTACLE.mix(0.45).filled())))?;
        if i == 0 {
            s.label("obstacle")
                .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 16, y + 5)], OBSTACLE.mix(0.45).filled()));
        }
        chart.draw_series(std::iter::once(PathElement::new(pts, OBSTACLE.stroke_width(1))))?;
    }
    for (i, c) in sc.wall_circles.iter().enumerate() {
        let s = chart.draw_series(std::iter::once(Polygon::new(
            circle_points(c[0], c[1], c[2], 32),
            WALL.mix(0.35).filled(),
        )))?;
        if i == 0 {
            s.label("wall circle")
                .legend(|(x, y)| Circle::new((x + 8, y), 5, WALL.mix(0.35).filled()));
        }
    }
    for (i, w) in sc.walls.iter().enumerate() {
        let s = chart.draw_series(std::iter::once(PathElement::new(
            vec![(w[0], w[1]), (w[2], w[3])],
            WALL.stroke_width(2),
        )))?;
        if i == 0 {
            s.label("wall")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], WALL.stroke_width(2)));
        }
    }

    // Footprints along the way, about every 2 s, and the final one.
    let dt = sc.controller.dt;
    let every = ((2.0 / dt).round() as usize).max(1);
    let mut prints: Vec<[f64; 3]> = input.steps.iter().step_by(every).map(|s| s.state).collect();
    prints.push(input.final_state);
    for (i, p) in prints.iter().enumerate() {
        let heading = vec![(p[0], p[1]), (p[0] + rr * p[2].cos(), p[1] + rr * p[2].sin())];
        chart.draw_series(std::iter::once(PathElement::new(
            heading,
            PATH.mix(0.5).stroke_width(1),
        )))?;
        let s = chart.draw_series(std::iter::once(PathElement::new(
            circle_points(p[0], p[1], rr, 48),
            PATH.mix(0.35).stroke_width(1),
        )))?;
        if i == 0 {
            s.label("footprint, every 2 s")
                .legend(|(x, y)| Circle::new((x + 8, y), 5, PATH.mix(0.35).stroke_width(1)));
        }
    }
    chart
        .draw_series(std::iter::once(PathElement::new(path, PATH.stroke_width(2))))?
        .label("robot path")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], PATH.stroke_width(2)));

    for (pose, color, name) in [(sc.start, START, "start"), (sc.goal, GOAL, "goal")] {
        let arrow = vec![
            (pose[0], pose[1]),
            (pose[0] + 1.6 * rr * pose[2].cos(), pose[1] + 1.6 * rr * pose[2].sin()),
        ];
        chart.draw_series(std::iter::once(PathElement::new(arrow, color.stroke_width(2))))?;
        chart
            .draw_series(std::iter::once(Circle::new((pose[0], pose[1]), 6, color.filled())))?
            .label(name)
            .legend(move |(x, y)| Circle::new((x + 8, y), 5, color.filled()));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .label_font(("sans-serif", 14))
        .draw()?;
    Ok(())
}

/// Time axis end: the last step's end, at least one step.
fn t_end(input: &PlotInput<'_>) -> f64 {
    let dt = input.scenario.controller.dt;
    input.steps.last().map_or(dt, |s| s.t + dt)
}

/// A piecewise-constant signal (held over each step) as a polyline.
fn stairs(steps: &[StepRecord], dt: f64, f: impl Fn(&StepRecord) -> f64) -> Vec<(f64, f64)> {
    steps
        .iter()
        .flat_map(|s| {
            let v = f(s);
            [(s.t, v), (s.t + dt, v)]
        })
        .collect()
}

fn range_of(values: impl Iterator<Item = f64>, at_least: (f64, f64)) -> (f64, f64) {
    let (mut lo, mut hi) = at_least;
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    let pad = 0.08 * (hi - lo).max(1e-3);
    (lo - pad, hi + pad)
}

fn velocities<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, input: &PlotInput<'_>) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let dt = input.scenario.controller.dt;
    let g = input.geometry;
    let twist = |s: &StepRecord| g.forward(&s.u);
    type Signal<'a> = Box<dyn Fn(&StepRecord) -> f64 + 'a>;
    let series: [(&str, RGBColor, Signal<'_>); 3] = [
        ("vx (m/s)", WHEELS[0], Box::new(move |s| twist(s).vx_m_s)),
        ("vy (m/s)", WHEELS[1], Box::new(move |s| twist(s).vy_m_s)),
        ("wz (rad/s)", WHEELS[2], Box::new(move |s| twist(s).wz_rad_s)),
    ];
    let all: Vec<f64> = series.iter().flat_map(|(_, _, f)| input.steps.iter().map(f)).collect();
    let (lo, hi) = range_of(all.into_iter(), (-0.1, 0.1));
    let mut chart = ChartBuilder::on(area)
        .caption("body velocities (Fig. 6b)", ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(38)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..t_end(input), lo..hi)?;
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc("m/s, rad/s")
        .light_line_style(BLACK.mix(0.05))
        .draw()?;
    for (name, color, f) in &series {
        let color = *color;
        chart
            .draw_series(LineSeries::new(stairs(input.steps, dt, f), color.stroke_width(2)))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .label_font(("sans-serif", 14))
        .draw()?;
    Ok(())
}

fn wheel_speeds<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, input: &PlotInput<'_>) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let sc = input.scenario;
    let dt = sc.controller.dt;
    let (lo, hi) = range_of(input.steps.iter().flat_map(|s| s.u), (sc.robot.u_min, sc.robot.u_max));
    let t1 = t_end(input);
    let mut chart = ChartBuilder::on(area)
        .caption("wheel speeds (Fig. 6d)", ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(38)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..t1, lo..hi)?;
    chart
        .configure_mesh()
        .x_desc("t (s)")
        .y_desc("rad/s")
        .light_line_style(BLACK.mix(0.05))
        .draw()?;
    // Wheels 0, 1 wide and 2, 3 narrow on top: with no yaw rate FL = RR and FR = RL, and the
    // pairs stay visible.
    for (i, name) in ["FL", "FR", "RL", "RR"].iter().enumerate() {
        let color = WHEELS[i];
        let width = if i < 2 { 5 } else { 2 };
        chart
            .draw_series(LineSeries::new(
                stairs(input.steps, dt, |s| s.u[i]),
                color.stroke_width(width),
            ))?
            .label(format!("w{i} {name}"))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2)));
    }
    for (k, limit) in [sc.robot.u_min, sc.robot.u_max].into_iter().enumerate() {
        let dashes: Vec<PathElement<(f64, f64)>> = (0..)
            .map(|j| f64::from(j) * t1 / 60.0)
            .take_while(|&t| t < t1)
            .map(|t| {
                PathElement::new(
                    vec![(t, limit), ((t + 0.5 * t1 / 60.0).min(t1), limit)],
                    BLACK.stroke_width(1),
                )
            })
            .collect();
        let s = chart.draw_series(dashes)?;
        if k == 0 {
            s.label("limits u_min, u_max")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK.stroke_width(1)));
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .label_font(("sans-serif", 14))
        .draw()?;
    Ok(())
}
