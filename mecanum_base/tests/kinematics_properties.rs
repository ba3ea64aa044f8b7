//! Property tests of the mecanum kinematics over many seeded random twists, wheel speeds and
//! geometries: forward(inverse(v)) == v, the forward map's null space (wheels fighting each
//! other), the general per-wheel model of Table 1 equal to the closed forms, and saturation that
//! keeps the direction of motion. (Seeded `rand` loops: the crate has no proptest dev-dependency.)

use mecanum_base::general_model::{GeneralModel, GeneralModelError, WheelParams};
use mecanum_base::{saturate_uniform, BodyTwist, MecanumGeometry};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

const CASES: usize = 2000;

fn geometry(rng: &mut StdRng) -> MecanumGeometry {
    MecanumGeometry::new(
        rng.random_range(0.02..0.5),
        rng.random_range(0.05..1.0),
        rng.random_range(0.05..1.0),
    )
    .expect("positive lengths")
}

fn twist(rng: &mut StdRng) -> BodyTwist {
    BodyTwist {
        vx_m_s: rng.random_range(-3.0..3.0),
        vy_m_s: rng.random_range(-3.0..3.0),
        wz_rad_s: rng.random_range(-5.0..5.0),
    }
}

fn close(a: BodyTwist, b: BodyTwist, tol: f64) -> bool {
    (a.vx_m_s - b.vx_m_s).abs() <= tol && (a.vy_m_s - b.vy_m_s).abs() <= tol && (a.wz_rad_s - b.wz_rad_s).abs() <= tol
}

#[test]
fn forward_of_inverse_is_identity() {
    let mut rng = StdRng::seed_from_u64(1);
    for _ in 0..CASES {
        let g = geometry(&mut rng);
        let v = twist(&mut rng);
        let back = g.forward(&g.inverse(v));
        assert!(close(back, v, 1e-9), "{g:?} {v:?} -> {back:?}");
    }
}

#[test]
fn null_space_of_forward_is_wheels_fighting() {
    let mut rng = StdRng::seed_from_u64(2);
    let n = [1.0, 1.0, -1.0, -1.0];
    for _ in 0..CASES {
        let g = geometry(&mut rng);
        let t: f64 = rng.random_range(-10.0..10.0);
        // Spinning the wheels along n moves nothing...
        let still = g.forward(&n.map(|x| x * t));
        assert!(close(still, BodyTwist::default(), 1e-12), "{still:?}");
        // ...adding it to any command changes nothing...
        let w: [f64; 4] = std::array::from_fn(|_| rng.random_range(-5.0..5.0));
        let shifted: [f64; 4] = std::array::from_fn(|i| w[i] + t * n[i]);
        assert!(close(g.forward(&w), g.forward(&shifted), 1e-9));
        // ...and inverse kinematics never produces it (its range is orthogonal to n).
        let wi = g.inverse(twist(&mut rng));
        let along: f64 = wi.iter().zip(&n).map(|(a, b)| a * b).sum();
        assert!(along.abs() < 1e-9, "{along}");
    }
    // The null space is exactly one-dimensional: J has rank 3 (J J' invertible).
    let g = MecanumGeometry::new(0.1, 0.3, 0.2).expect("valid");
    let j = g.forward_matrix();
    let mut jjt = [[0.0; 3]; 3];
    for (a, row) in jjt.iter_mut().enumerate() {
        for (b, v) in row.iter_mut().enumerate() {
            *v = (0..4).map(|i| j[a][i] * j[b][i]).sum();
        }
    }
    let det = jjt[0][0] * (jjt[1][1] * jjt[2][2] - jjt[1][2] * jjt[2][1])
        - jjt[0][1] * (jjt[1][0] * jjt[2][2] - jjt[1][2] * jjt[2][0])
        + jjt[0][2] * (jjt[1][0] * jjt[2][1] - jjt[1][1] * jjt[2][0]);
    assert!(det.abs() > 1e-9, "rank < 3: det {det}");
}

#[test]
fn general_model_of_table_1_equals_closed_forms() {
    let mut rng = StdRng::seed_from_u64(3);
    for _ in 0..CASES {
        let g = geometry(&mut rng);
        let m = GeneralModel::mecanum(&g).expect("table 1 is full rank");
        let v = twist(&mut rng);
        let wg = m.inverse(v);
        let wc = g.inverse(v);
        for i in 0..4 {
            assert!((wg[i] - wc[i]).abs() < 1e-9, "wheel {i}: {} vs {}", wg[i], wc[i]);
        }
        let w: [f64; 4] = std::array::from_fn(|_| rng.random_range(-5.0..5.0));
        let fg = m.forward(&w).expect("4 speeds");
        assert!(close(fg, g.forward(&w), 1e-9), "{fg:?} vs {:?}", g.forward(&w));
        let fm = m.forward_matrix();
        let jc = g.forward_matrix();
        for a in 0..3 {
            for i in 0..4 {
                assert!((fm[a][i] - jc[a][i]).abs() < 1e-9);
            }
        }
    }
}

#[test]
fn general_model_round_trips_other_bases() {
    // A three-wheel omni base (Kiwi): wheels at 120 degrees, rollers at 90 degrees (gamma = 0).
    let mut rng = StdRng::seed_from_u64(4);
    for _ in 0..200 {
        let l = rng.random_range(0.1..0.5);
        let r = rng.random_range(0.02..0.1);
        let phase: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        let wheels = (0..3)
            .map(|i| WheelParams {
                alpha_rad: phase + i as f64 * std::f64::consts::TAU / 3.0,
                beta_rad: 0.0,
                gamma_rad: 0.0,
                arm_m: l,
                radius_m: r,
            })
            .collect();
        let m = GeneralModel::new(wheels).expect("kiwi is full rank");
        let v = twist(&mut rng);
        let back = m.forward(&m.inverse(v)).expect("3 speeds");
        assert!(close(back, v, 1e-9), "{v:?} -> {back:?}");
    }
    // Two wheels cannot determine a planar twist; a wrong-length command is rejected.
    let w = WheelParams {
        alpha_rad: 0.0,
        beta_rad: 0.0,
        gamma_rad: 0.0,
        arm_m: 0.2,
        radius_m: 0.05,
    };
    assert_eq!(
        GeneralModel::new(vec![w, w]).err(),
        Some(GeneralModelError::RankDeficient)
    );
    let m = GeneralModel::mecanum(&MecanumGeometry::new(0.1, 0.3, 0.2).expect("valid")).expect("valid");
    assert!(matches!(
        m.forward(&[1.0, 2.0]),
        Err(GeneralModelError::WrongLength { .. })
    ));
    let bad = WheelParams {
        gamma_rad: std::f64::consts::FRAC_PI_2,
        ..w
    };
    assert!(matches!(
        GeneralModel::new(vec![w, w, bad]),
        Err(GeneralModelError::BadWheel { wheel: 2, .. })
    ));
}

#[test]
fn saturation_keeps_the_direction_of_motion() {
    let mut rng = StdRng::seed_from_u64(5);
    for _ in 0..CASES {
        let g = geometry(&mut rng);
        let w: [f64; 4] = std::array::from_fn(|_| rng.random_range(-20.0..20.0));
        let limit = rng.random_range(0.5..10.0);
        let (ws, s) = saturate_uniform(w, limit);
        assert!(ws.iter().all(|x| x.abs() <= limit + 1e-12));
        assert!(s > 0.0 && s <= 1.0);
        let (a, b) = (g.forward(&w), g.forward(&ws));
        // b = s * a component-wise: same direction, same curvature.
        assert!(close(
            b,
            BodyTwist {
                vx_m_s: s * a.vx_m_s,
                vy_m_s: s * a.vy_m_s,
                wz_rad_s: s * a.wz_rad_s
            },
            1e-9
        ));
    }
}
