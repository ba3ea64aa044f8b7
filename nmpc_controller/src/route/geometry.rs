//! Plane geometry of the route planner: distances, angles, tangents from a point to a circle and
//! the four bitangents of two circles.

use std::f64::consts::TAU;

/// A point or vector in the plane (m).
pub type P2 = [f64; 2];

pub fn sub(a: P2, b: P2) -> P2 {
    [a[0] - b[0], a[1] - b[1]]
}

pub fn dist(a: P2, b: P2) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The point at angle `theta` on the circle of centre `c` and radius `r`.
pub fn on_circle(c: P2, r: f64, theta: f64) -> P2 {
    let (s, co) = theta.sin_cos();
    [c[0] + r * co, c[1] + r * s]
}

/// `theta` in `[0, 2 pi)`.
pub fn norm_angle(theta: f64) -> f64 {
    let a = theta.rem_euclid(TAU);
    if a >= TAU {
        0.0
    } else {
        a
    }
}

/// Squared distance from point `p` to segment `a`-`b`.
pub fn seg_dist2(a: P2, b: P2, p: P2) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (qx, qy) = (a[0] + t * dx - p[0], a[1] + t * dy - p[1]);
    qx * qx + qy * qy
}

fn cross(o: P2, a: P2, b: P2) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// Whether the closed segments `a`-`b` and `c`-`d` meet (touching counts).
pub fn segments_meet(a: P2, b: P2, c: P2, d: P2) -> bool {
    let scale = 1e-12 * (1.0 + a[0].abs() + a[1].abs() + c[0].abs() + c[1].abs());
    let d1 = cross(c, d, a);
    let d2 = cross(c, d, b);
    let d3 = cross(a, b, c);
    let d4 = cross(a, b, d);
    let sign = |v: f64| {
        if v > scale {
            1
        } else if v < -scale {
            -1
        } else {
            0
        }
    };
    let (s1, s2, s3, s4) = (sign(d1), sign(d2), sign(d3), sign(d4));
    if s1 * s2 < 0 && s3 * s4 < 0 {
        return true;
    }
    let within = |p: P2, q: P2, r: P2| {
        r[0] >= p[0].min(q[0]) - scale
            && r[0] <= p[0].max(q[0]) + scale
            && r[1] >= p[1].min(q[1]) - scale
            && r[1] <= p[1].max(q[1]) + scale
    };
    (s1 == 0 && within(c, d, a))
        || (s2 == 0 && within(c, d, b))
        || (s3 == 0 && within(a, b, c))
        || (s4 == 0 && within(a, b, d))
}

/// Parameters `t` in `[0, 1]` where segment `a`-`b` crosses the circle `(c, r)`.
pub fn segment_circle_crossings(a: P2, b: P2, c: P2, r: f64) -> impl Iterator<Item = f64> {
    let d = sub(b, a);
    let f = sub(a, c);
    let qa = d[0] * d[0] + d[1] * d[1];
    let qb = 2.0 * (f[0] * d[0] + f[1] * d[1]);
    let qc = f[0] * f[0] + f[1] * f[1] - r * r;
    let disc = qb * qb - 4.0 * qa * qc;
    let roots = if qa > 0.0 && disc >= 0.0 {
        let s = disc.sqrt();
        [(-qb - s) / (2.0 * qa), (-qb + s) / (2.0 * qa)]
    } else {
        [f64::NAN, f64::NAN]
    };
    roots.into_iter().filter(|t| (0.0..=1.0).contains(t))
}

/// The two points where the tangents from `p` touch the circle `(c, r)`, as angles on the
/// circle, when `p` is outside it.
pub fn point_tangent_angles(p: P2, c: P2, r: f64) -> Option<[f64; 2]> {
    let v = sub(p, c);
    let d = v[0].hypot(v[1]);
    if d <= r || d == 0.0 {
        return None;
    }
    let base = v[1].atan2(v[0]);
    let half = (r / d).acos();
    Some([base + half, base - half])
}

/// One common tangent of two circles: the touching angle on each.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bitangent {
    /// Angle of the touching point on the first circle.
    pub theta1: f64,
    /// Angle of the touching point on the second circle.
    pub theta2: f64,
}

/// The common tangents of circles `(c1, r1)` and `(c2, r2)`, indexed by kind: 0, 1 the outer
/// ones (both circles on the same side), 2, 3 the inner ones (crossing between them). `None`
/// where a kind does not exist (overlapping circles have no inner tangents, nested ones none).
pub fn bitangents(c1: P2, r1: f64, c2: P2, r2: f64) -> [Option<Bitangent>; 4] {
    let dv = sub(c2, c1);
    let d = dv[0].hypot(dv[1]);
    let mut out = [None; 4];
    if d == 0.0 {
        return out;
    }
    let base = dv[1].atan2(dv[0]);
    // Outer: normal n with n . (c2 - c1) = r1 - r2; both touching points at c + r n.
    let co = (r1 - r2) / d;
    if co.abs() <= 1.0 {
        let beta = co.acos();
        for (k, s) in [(0, 1.0), (1, -1.0)] {
            let a = base + s * beta;
            out[k] = Some(Bitangent { theta1: a, theta2: a });
        }
    }
    // Inner: n . (c2 - c1) = r1 + r2; touching points c1 + r1 n and c2 - r2 n.
    let ci = (r1 + r2) / d;
    if ci <= 1.0 {
        let beta = ci.acos();
        for (k, s) in [(2, 1.0), (3, -1.0)] {
            let a = base + s * beta;
            out[k] = Some(Bitangent {
                theta1: a,
                theta2: a + std::f64::consts::PI,
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bitangents_touch_both_circles() {
        let (c1, r1, c2, r2) = ([0.0, 0.0], 1.0, [5.0, 1.0], 0.5);
        let ts = bitangents(c1, r1, c2, r2);
        for t in ts.iter().flatten() {
            let p = on_circle(c1, r1, t.theta1);
            let q = on_circle(c2, r2, t.theta2);
            // the segment stays outside both circles (touches them)
            assert!(seg_dist2(p, q, c1).sqrt() >= r1 - 1e-12);
            assert!(seg_dist2(p, q, c2).sqrt() >= r2 - 1e-12);
            // and is perpendicular to both radii
            let d = sub(q, p);
            let n1 = sub(p, c1);
            let n2 = sub(q, c2);
            assert!((d[0] * n1[0] + d[1] * n1[1]).abs() < 1e-9);
            assert!((d[0] * n2[0] + d[1] * n2[1]).abs() < 1e-9);
        }
        assert_eq!(ts.iter().flatten().count(), 4);
        // overlapping: outer only
        assert_eq!(bitangents(c1, 1.0, [1.5, 0.0], 1.0).iter().flatten().count(), 2);
        // nested: none
        assert_eq!(bitangents(c1, 2.0, [0.5, 0.0], 1.0).iter().flatten().count(), 0);
    }

    #[test]
    fn point_tangents_are_perpendicular() {
        let (p, c, r) = ([3.0, 1.0], [0.0, 0.0], 1.2);
        for a in point_tangent_angles(p, c, r).expect("outside") {
            let t = on_circle(c, r, a);
            let d = sub(p, t);
            let n = sub(t, c);
            assert!((d[0] * n[0] + d[1] * n[1]).abs() < 1e-9);
        }
        assert!(point_tangent_angles([0.5, 0.0], c, r).is_none());
    }

    #[test]
    fn segments_meet_cases() {
        assert!(segments_meet([0.0, 0.0], [2.0, 2.0], [0.0, 2.0], [2.0, 0.0]));
        assert!(!segments_meet([0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]));
        // touching at an end
        assert!(segments_meet([0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [1.0, 1.0]));
        assert!(!segments_meet([0.0, 0.0], [1.0, 0.0], [1.1, -1.0], [1.1, 1.0]));
    }
}
