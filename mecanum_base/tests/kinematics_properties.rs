//! Property tests (proptest) of the mecanum kinematics over random twists, wheel speeds and
//! geometries (lengths log-uniform over three decades): forward(inverse(v)) == v, the forward map's
//! null space is exactly the wheels fighting each other ([1, 1, -1, -1]), `twist_wheels` is the
//! projection that removes it, the general per-wheel model of Table 1 equals the closed forms (and
//! the general model is the least-squares inverse for other bases too), and uniform saturation
//! (symmetric and box) keeps the direction, respects the limit and uses the largest factor in
//! (0, 1]. Tolerances are relative to the size of the quantities compared.

use mecanum_base::general_model::{GeneralModel, GeneralModelError, WheelParams};
use mecanum_base::{saturate_uniform, saturate_uniform_box, BodyTwist, MecanumGeometry, WheelSpeeds};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, TAU};

/// Relative tolerance: a few roundings of sums of four terms.
const TOL: f64 = 64.0 * f64::EPSILON;
/// The null-space direction of the forward map: front wheels forward, rear wheels backward.
const N: WheelSpeeds = [1.0, 1.0, -1.0, -1.0];

/// A value log-uniform in [lo, hi] (both > 0).
fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..=hi.ln()).prop_map(f64::exp)
}

/// A signed value: exactly zero sometimes, otherwise magnitude log-uniform in [lo, hi].
fn signed(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        1 => Just(0.0),
        8 => (log_uniform(lo, hi), any::<bool>()).prop_map(|(m, neg)| if neg { -m } else { m }),
    ]
}

/// Any valid geometry: wheel radius 1 mm..1 m, half wheel-base and half track 1 cm..10 m.
fn geometry() -> impl Strategy<Value = MecanumGeometry> {
    (log_uniform(1e-3, 1.0), log_uniform(1e-2, 10.0), log_uniform(1e-2, 10.0))
        .prop_map(|(r, lx, ly)| MecanumGeometry::new(r, lx, ly).expect("positive lengths"))
}

fn twist() -> impl Strategy<Value = BodyTwist> {
    (signed(1e-4, 1e2), signed(1e-4, 1e2), signed(1e-4, 1e2)).prop_map(|(vx, vy, wz)| BodyTwist {
        vx_m_s: vx,
        vy_m_s: vy,
        wz_rad_s: wz,
    })
}

fn wheels() -> impl Strategy<Value = WheelSpeeds> {
    prop::array::uniform4(signed(1e-3, 1e3))
}

/// Size of a twist in m/s (the yaw rate weighted by the lever arm `k`).
fn twist_size(v: BodyTwist, k: f64) -> f64 {
    v.vx_m_s.abs() + v.vy_m_s.abs() + k * v.wz_rad_s.abs()
}

/// Largest component difference of two twists in m/s (yaw weighted by `k`).
fn twist_diff(a: BodyTwist, b: BodyTwist, k: f64) -> f64 {
    (a.vx_m_s - b.vx_m_s)
        .abs()
        .max((a.vy_m_s - b.vy_m_s).abs())
        .max(k * (a.wz_rad_s - b.wz_rad_s).abs())
}

fn scaled(v: BodyTwist, s: f64) -> BodyTwist {
    BodyTwist {
        vx_m_s: s * v.vx_m_s,
        vy_m_s: s * v.vy_m_s,
        wz_rad_s: s * v.wz_rad_s,
    }
}

fn l1(w: &[f64]) -> f64 {
    w.iter().map(|x| x.abs()).sum()
}

fn peak(w: &[f64]) -> f64 {
    w.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
}

/// `w` without its component along the null space: `w - (n.w / |n|^2) n`.
fn project_out_null(w: &WheelSpeeds) -> WheelSpeeds {
    let c = dot(w, &N) / 4.0;
    std::array::from_fn(|i| w[i] - c * N[i])
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 4096, ..ProptestConfig::default() })]

    #[test]
    fn forward_of_inverse_is_identity(g in geometry(), v in twist()) {
        let k = g.lever_m();
        let back = g.forward(&g.inverse(v));
        prop_assert!(twist_diff(back, v, k) <= TOL * twist_size(v, k), "{:?} {:?} -> {:?}", g, v, back);
    }

    /// Spinning the wheels along n moves nothing, adding it to a command changes nothing, inverse
    /// kinematics never produces it, and nothing else is lost: the forward map is, up to the
    /// factor r/2, an isometry on the complement of n (|(vx, vy, k wz)| = r/2 |w - proj_n w|),
    /// so the null space is exactly the line through n.
    #[test]
    fn null_space_of_forward_is_exactly_wheels_fighting(g in geometry(), w in wheels(), t in signed(1e-3, 1e3),
        v in twist()) {
        let (k, r) = (g.lever_m(), g.wheel_radius_m);
        let still = g.forward(&N.map(|x| x * t));
        prop_assert!(twist_diff(still, BodyTwist::default(), k) <= TOL * r * t.abs(), "{:?}", still);

        let shifted: WheelSpeeds = std::array::from_fn(|i| w[i] + t * N[i]);
        let (a, b) = (g.forward(&w), g.forward(&shifted));
        prop_assert!(twist_diff(a, b, k) <= TOL * r * l1(&shifted), "{:?} vs {:?}", a, b);

        let wi = g.inverse(v);
        prop_assert!(dot(&wi, &N).abs() <= TOL * l1(&wi), "inverse has a null part: {:?}", wi);

        let p = project_out_null(&w);
        let norm = (a.vx_m_s.powi(2) + a.vy_m_s.powi(2) + (k * a.wz_rad_s).powi(2)).sqrt();
        let expect = r / 2.0 * dot(&p, &p).sqrt();
        prop_assert!((norm - expect).abs() <= TOL * r * l1(&w), "|J w| = {} but r/2 |p| = {}", norm, expect);
    }

    /// `twist_wheels` keeps the twist, is exactly the orthogonal projection removing the null-space
    /// part (so it is idempotent), and leaves wheel speeds from inverse kinematics unchanged.
    #[test]
    fn twist_wheels_is_the_projection_off_the_null_space(g in geometry(), w in wheels(), v in twist()) {
        let k = g.lever_m();
        let t = g.twist_wheels(&w);
        let scale = l1(&w);
        let (a, b) = (g.forward(&w), g.forward(&t));
        prop_assert!(twist_diff(a, b, k) <= TOL * g.wheel_radius_m * scale, "{:?} vs {:?}", a, b);
        prop_assert!(dot(&t, &N).abs() <= TOL * scale, "null part left: {:?}", t);
        let p = project_out_null(&w);
        prop_assert!(max_diff(&t, &p) <= TOL * scale, "{:?} is not the projection {:?}", t, p);
        prop_assert!(max_diff(&g.twist_wheels(&t), &t) <= TOL * scale, "not idempotent");
        let wi = g.inverse(v);
        prop_assert!(max_diff(&g.twist_wheels(&wi), &wi) <= TOL * l1(&wi), "changed an inverse command {:?}", wi);
    }

    #[test]
    fn general_model_of_table_1_equals_closed_forms(g in geometry(), v in twist(), w in wheels()) {
        let (k, r) = (g.lever_m(), g.wheel_radius_m);
        let m = GeneralModel::mecanum(&g).expect("table 1 is full rank");
        let (wg, wc) = (m.inverse(v), g.inverse(v));
        prop_assert_eq!(wg.len(), 4);
        prop_assert!(max_diff(&wg, &wc) <= TOL * l1(&wc), "{:?} vs {:?}", wg, wc);

        let (fg, fc) = (m.forward(&w).expect("4 speeds"), g.forward(&w));
        prop_assert!(twist_diff(fg, fc, k) <= TOL * r * l1(&w), "{:?} vs {:?}", fg, fc);

        // Matrices: J (3x4) and M (4x3), the columns of M being the inverse of unit twists.
        let (fm, jc) = (m.forward_matrix(), g.forward_matrix());
        for a in 0..3 {
            prop_assert_eq!(fm[a].len(), 4);
            let row_scale = l1(&jc[a]);
            prop_assert!(max_diff(&fm[a], &jc[a]) <= TOL * row_scale, "row {}: {:?} vs {:?}", a, fm[a], jc[a]);
        }
        let units = [(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
            .map(|(vx, vy, wz)| g.inverse(BodyTwist { vx_m_s: vx, vy_m_s: vy, wz_rad_s: wz }));
        let mm = m.inverse_matrix();
        prop_assert_eq!(mm.len(), 4);
        for (i, row) in mm.iter().enumerate() {
            let closed = [units[0][i], units[1][i], units[2][i]];
            prop_assert!(max_diff(row, &closed) <= TOL * l1(&closed), "wheel {}: {:?} vs {:?}", i, row, closed);
        }
    }

    /// The general model is not mecanum-specific: a three-wheel omni base (Kiwi: wheels 120 degrees
    /// apart, rollers at 90 degrees to the wheel plane, gamma = 0) has the textbook closed form
    /// `w_i = (vx sin(alpha_i) - vy cos(alpha_i) - l wz) / r` (positive spin clockwise seen from
    /// above) and round-trips every twist.
    #[test]
    fn general_model_of_a_kiwi_base_equals_its_closed_form(l in log_uniform(1e-2, 10.0),
        r in log_uniform(1e-3, 1.0), phase in 0.0..TAU, v in twist()) {
        let wheels = (0..3)
            .map(|i| WheelParams {
                alpha_rad: phase + i as f64 * TAU / 3.0,
                beta_rad: 0.0,
                gamma_rad: 0.0,
                arm_m: l,
                radius_m: r,
            })
            .collect();
        let m = GeneralModel::new(wheels).expect("kiwi is full rank");
        let w = m.inverse(v);
        let closed: Vec<f64> = (0..3)
            .map(|i| {
                let a = phase + i as f64 * TAU / 3.0;
                (v.vx_m_s * a.sin() - v.vy_m_s * a.cos() - l * v.wz_rad_s) / r
            })
            .collect();
        prop_assert!(max_diff(&w, &closed) <= TOL * l1(&closed), "{:?} vs {:?}", w, closed);
        let back = m.forward(&w).expect("3 speeds");
        prop_assert!(twist_diff(back, v, l) <= TOL * twist_size(v, l), "{:?} -> {:?}", v, back);
    }

    /// Any base of 3 to 6 Swedish wheels (irregular angles, arms, radii and roller angles, so the
    /// normal matrix M'M is not diagonal): forward is the left inverse of inverse, and for any wheel
    /// speeds it is the least-squares twist (the residual `M xi - w` is orthogonal to M's columns).
    /// Tolerances grow with a bound on the condition number of M'M (trace^3 / (4 det)).
    #[test]
    fn general_model_is_the_least_squares_inverse_of_any_base(
        params in prop::collection::vec(
            (-0.3f64..0.3, -0.5f64..0.5, -0.8f64..0.8, log_uniform(0.05, 2.0), log_uniform(0.02, 0.3)),
            3..=6,
        ),
        v in twist(),
        wr in prop::collection::vec(signed(1e-3, 1e3), 6),
    ) {
        let n = params.len();
        let wheels: Vec<WheelParams> = params
            .iter()
            .enumerate()
            .map(|(i, &(jitter, beta, gamma, arm, radius))| WheelParams {
                alpha_rad: i as f64 * TAU / n as f64 + jitter,
                beta_rad: beta,
                gamma_rad: gamma,
                arm_m: arm,
                radius_m: radius,
            })
            .collect();
        let m = GeneralModel::new(wheels).expect("spread wheels are full rank");
        let mm = m.inverse_matrix();
        let col = |c: usize| mm.iter().map(|row| row[c]).collect::<Vec<f64>>();
        let cols = [col(0), col(1), col(2)];
        let nm: [[f64; 3]; 3] = std::array::from_fn(|a| std::array::from_fn(|b| dot(&cols[a], &cols[b])));
        let det = nm[0][0] * (nm[1][1] * nm[2][2] - nm[1][2] * nm[2][1])
            - nm[0][1] * (nm[1][0] * nm[2][2] - nm[1][2] * nm[2][0])
            + nm[0][2] * (nm[1][0] * nm[2][1] - nm[1][1] * nm[2][0]);
        let kappa = (nm[0][0] + nm[1][1] + nm[2][2]).powi(3) / (4.0 * det);
        prop_assume!(kappa < 1e8, "nearly degenerate base, kappa {}", kappa);
        let tol = TOL * kappa;

        let back = m.forward(&m.inverse(v)).expect("n speeds");
        prop_assert!(twist_diff(back, v, 1.0) <= tol * twist_size(v, 1.0), "{:?} -> {:?}", v, back);

        let w = &wr[..n];
        let xi = m.forward(w).expect("n speeds");
        let residual: Vec<f64> = m.inverse(xi).iter().zip(w).map(|(f, x)| f - x).collect();
        for (c, column) in cols.iter().enumerate() {
            let along = dot(column, &residual);
            prop_assert!(along.abs() <= tol * l1(column) * l1(w), "column {} . residual = {}", c, along);
        }
    }

    /// A wheel whose rollers are parallel to its drive direction (|gamma| >= pi/2) is rejected,
    /// named by its index, and so are fewer than three wheels.
    #[test]
    fn general_model_rejects_bad_wheels(n in 3usize..6, bad in 0usize..6, gamma in FRAC_PI_2..3.0,
        neg in any::<bool>()) {
        let good = WheelParams { alpha_rad: 0.3, beta_rad: 0.1, gamma_rad: 0.2, arm_m: 0.2, radius_m: 0.05 };
        let bad = bad % n;
        let mut wheels = vec![good; n];
        wheels[bad].gamma_rad = if neg { -gamma } else { gamma };
        let err = GeneralModel::new(wheels).err();
        prop_assert!(matches!(err, Some(GeneralModelError::BadWheel { wheel, .. }) if wheel == bad), "{:?}", err);
        prop_assert_eq!(GeneralModel::new(vec![good; n % 3]).err(), Some(GeneralModelError::RankDeficient));
    }

    /// Symmetric saturation: the factor is in (0, 1], every wheel is scaled by it (so the twist is
    /// scaled by it: same direction, same curvature), no wheel exceeds the limit, and the factor is
    /// the largest that does it (1 when nothing exceeds the limit, else the peak wheel ends at it).
    #[test]
    fn saturation_keeps_direction_and_respects_the_limit(g in geometry(), w in wheels(),
        limit in log_uniform(1e-2, 1e2)) {
        let k = g.lever_m();
        let (ws, s) = saturate_uniform(w, limit);
        prop_assert!(s > 0.0 && s <= 1.0, "factor {}", s);
        prop_assert!(peak(&ws) <= limit * (1.0 + TOL), "peak {} > {}", peak(&ws), limit);
        let sw = w.map(|x| s * x);
        prop_assert!(max_diff(&ws, &sw) <= TOL * l1(&sw), "{:?} is not {} * {:?}", ws, s, w);
        let (a, b) = (g.forward(&w), g.forward(&ws));
        prop_assert!(twist_diff(b, scaled(a, s), k) <= TOL * g.wheel_radius_m * l1(&w), "{:?} vs {} * {:?}", b, s, a);
        if peak(&w) <= limit {
            prop_assert_eq!((ws, s), (w, 1.0));
        } else {
            prop_assert!(peak(&ws) >= limit * (1.0 - TOL), "factor {} is not the largest: peak {}", s, peak(&ws));
        }
    }

    #[test]
    fn saturation_with_an_invalid_limit_stops(w in wheels(),
        limit in prop_oneof![Just(0.0), Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY), -1e3..0.0]) {
        prop_assert_eq!(saturate_uniform(w, limit), ([0.0; 4], 0.0));
    }

    /// Box saturation (min < 0 < max, not symmetric): the same promises against each bound, and a
    /// symmetric box is exactly `saturate_uniform`.
    #[test]
    fn box_saturation_keeps_direction_and_respects_the_box(g in geometry(), w in wheels(),
        lo in log_uniform(1e-2, 1e2), hi in log_uniform(1e-2, 1e2)) {
        let (k, min, max) = (g.lever_m(), -lo, hi);
        let (ws, s) = saturate_uniform_box(w, min, max);
        prop_assert!(s > 0.0 && s <= 1.0, "factor {}", s);
        prop_assert!(ws.iter().all(|&x| x >= min * (1.0 + TOL) && x <= max * (1.0 + TOL)), "{:?} outside [{}, {}]",
            ws, min, max);
        let sw = w.map(|x| s * x);
        prop_assert!(max_diff(&ws, &sw) <= TOL * l1(&sw), "{:?} is not {} * {:?}", ws, s, w);
        let (a, b) = (g.forward(&w), g.forward(&ws));
        prop_assert!(twist_diff(b, scaled(a, s), k) <= TOL * g.wheel_radius_m * l1(&w), "{:?} vs {} * {:?}", b, s, a);
        if w.iter().all(|&x| (min..=max).contains(&x)) {
            prop_assert_eq!((ws, s), (w, 1.0));
        } else {
            let at_bound = ws.iter().any(|&x| x >= max * (1.0 - TOL) || x <= min * (1.0 - TOL));
            prop_assert!(at_bound, "factor {} is not the largest: {:?} in [{}, {}]", s, ws, min, max);
        }
        prop_assert_eq!(saturate_uniform_box(w, -lo, lo), saturate_uniform(w, lo));
    }

    /// A box without zero, a NaN bound or a non-finite wheel speed stops every wheel (factor 0); so
    /// does a wheel on the wrong side of a zero bound, since only the factor 0 brings it inside.
    #[test]
    fn box_saturation_of_bad_input_stops(w in wheels(), a in log_uniform(1e-2, 1e2), b in log_uniform(1e-2, 1e2),
        which in 0usize..4, bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY)]) {
        let (lo, hi) = (a.min(b), a.max(b));
        prop_assert_eq!(saturate_uniform_box(w, lo, hi).1, 0.0, "box [{}, {}] without zero", lo, hi);
        prop_assert_eq!(saturate_uniform_box(w, -hi, -lo).1, 0.0, "box [{}, {}] without zero", -hi, -lo);
        prop_assert_eq!(saturate_uniform_box(w, f64::NAN, hi).1, 0.0);
        prop_assert_eq!(saturate_uniform_box(w, -lo, f64::NAN).1, 0.0);
        let mut wb = w;
        wb[which] = bad;
        prop_assert_eq!(saturate_uniform_box(wb, -lo, hi).1, 0.0, "{:?}", wb);
        let mut wn = w;
        wn[which] = -a;
        let (ws, s) = saturate_uniform_box(wn, 0.0, hi);
        prop_assert!(s == 0.0 && ws.iter().all(|&x| x == 0.0), "{:?} into [0, {}] gave {:?}, {}", wn, hi, ws, s);
    }
}
