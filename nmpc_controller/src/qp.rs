//! The SQP's quadratic program: a fixed-pattern sparse QP in Clarabel's form
//! `min 1/2 z'Pz + q'z  s.t.  A z + s = b, s in {0}^m_eq x R+^m_in`, with variables ordered
//! stage-wise so the KKT matrix is banded. One Clarabel solver is built per pattern and its data
//! updated in place (`update_P/q/A/b`, which require the same sparsity pattern, presolve off and
//! structural zeros kept).
//!
//! Variables: `z = [x_0, u_0, x_1, u_1, ..., x_{N-1}, u_{N-1}, x_N]`, `x_k = [x, y, theta]`,
//! `u_k` = 4 wheel speeds. Rows, in order:
//! - zero cone: `x_0 = x_init` (3), then for k = 0..N-1 `x_{k+1} - A_k x_k - B_k u_k = c_k` (3 each);
//! - non-negative cone: per stage k `u_k <= u_max` (4) and `-u_k <= -u_min` (4); then per predicted
//!   state k = 1..N, K obstacle slots `-n . p_k <= -(d + n . c)` (inactive slot: `0 <= 1`).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SupportedConeT};

/// Sizes and index maps of the QP for horizon `n` and `slots` obstacle rows per predicted state.
#[derive(Debug, Clone)]
pub(crate) struct Layout {
    pub n: usize,
    pub slots: usize,
    pub nv: usize,
    pub n_eq: usize,
    pub m: usize,
}

impl Layout {
    pub fn new(n: usize, slots: usize) -> Self {
        let nv = 7 * n + 3;
        let n_eq = 3 + 3 * n;
        let m = n_eq + 8 * n + n * slots;
        Self { n, slots, nv, n_eq, m }
    }
    pub fn xcol(&self, k: usize) -> usize {
        7 * k
    }
    pub fn ucol(&self, k: usize) -> usize {
        7 * k + 3
    }
    pub fn row_dyn(&self, k: usize) -> usize {
        3 + 3 * k
    }
    pub fn row_bounds(&self, k: usize) -> usize {
        self.n_eq + 8 * k
    }
    /// Row of obstacle slot `s` of predicted state `k` (1..=N).
    pub fn row_obs(&self, k: usize, s: usize) -> usize {
        self.n_eq + 8 * self.n + (k - 1) * self.slots + s
    }
}

/// Entries of A per dynamics stage: 3 (identity on x_{k+1}) + 5 (A_k pattern) + 12 (B_k).
const DYN_ENTRIES: usize = 20;
/// Positions of A_k's structural non-zeros (f does not depend on x, y).
pub(crate) const A_PATTERN: [(usize, usize); 5] = [(0, 0), (1, 1), (2, 2), (0, 2), (1, 2)];

/// The QP data in a fixed logical entry order, the map to Clarabel's CSC order, and the solver.
pub(crate) struct Qp {
    pub layout: Layout,
    /// Values of A in logical order (see [`Qp::dyn_entry`], [`Qp::obs_entry`]).
    pub a_vals: Vec<f64>,
    /// CSC position of each logical entry.
    a_perm: Vec<usize>,
    /// (row, column) of each logical entry.
    a_coords: Vec<(usize, usize)>,
    a_csc: Vec<f64>,
    pub b: Vec<f64>,
    pub q: Vec<f64>,
    /// Base cost Hessian diagonal (2Q, 2R, 2P), length nv.
    pub p_diag: Vec<f64>,
    /// Per state k = 0..N, a symmetric 2x2 correction [xx, xy, yy] of the (x, y) Hessian block
    /// (obstacle-constraint curvature); zero for Gauss-Newton.
    pub p_xy: Vec<[f64; 3]>,
    /// Per stage k = 0..N-1, a correction [tt, tu_0..tu_3] of the (theta_k, u_k) Hessian block
    /// (the dynamics' curvature); zero for Gauss-Newton.
    pub p_tu: Vec<[f64; 5]>,
    p_csc: Vec<f64>,
    p_diag_pos: Vec<usize>,
    p_off_pos: Vec<usize>,
    /// CSC positions of the (theta_k, u_k,j) entries, per stage.
    p_tu_pos: Vec<[usize; 4]>,
    solver: DefaultSolver<f64>,
}

/// Clarabel options the QP is built with.
#[derive(Debug, Clone, Copy)]
pub(crate) struct QpOptions {
    pub max_iter: u32,
    pub tol: f64,
    pub iterative_refinement: bool,
}

/// What one QP solve returned.
pub(crate) enum QpOutcome {
    Solved { iterations: u32 },
    Infeasible,
    IterationLimit,
    Numerical(String),
}

impl Qp {
    /// Logical index of the first A entry of dynamics stage `k`.
    pub fn dyn_entry(k: usize) -> usize {
        3 + DYN_ENTRIES * k
    }
    fn bounds_entry(layout: &Layout, k: usize) -> usize {
        3 + DYN_ENTRIES * layout.n + 8 * k
    }
    /// Logical index of the two entries (x, y coefficients) of obstacle slot `s` at state `k`.
    pub fn obs_entry(layout: &Layout, k: usize, s: usize) -> usize {
        3 + DYN_ENTRIES * layout.n + 8 * layout.n + 2 * ((k - 1) * layout.slots + s)
    }

    /// Builds the pattern and a solver with the given initial values (the caller fills
    /// `a_vals`, `b`, `q`, `p_diag` through [`Qp::pattern_values`] first).
    pub fn build(
        layout: Layout,
        a_vals: Vec<f64>,
        b: Vec<f64>,
        q: Vec<f64>,
        p_diag: Vec<f64>,
        opts: QpOptions,
    ) -> Result<Self, String> {
        let QpOptions {
            max_iter,
            tol,
            iterative_refinement,
        } = opts;
        let coords = Self::pattern(&layout);
        debug_assert_eq!(coords.len(), a_vals.len());
        let mut order: Vec<usize> = (0..coords.len()).collect();
        order.sort_by_key(|&i| (coords[i].1, coords[i].0));
        let mut a_perm = vec![0; coords.len()];
        let mut colptr = vec![0usize; layout.nv + 1];
        let mut rowval = Vec::with_capacity(coords.len());
        let mut a_csc = Vec::with_capacity(coords.len());
        for (pos, &i) in order.iter().enumerate() {
            a_perm[i] = pos;
            colptr[coords[i].1 + 1] += 1;
            rowval.push(coords[i].0);
            a_csc.push(a_vals[i]);
        }
        for c in 0..layout.nv {
            colptr[c + 1] += colptr[c];
        }
        let a = CscMatrix::new(layout.m, layout.nv, colptr, rowval, a_csc.clone());
        // Upper-triangular P: the diagonal plus the (x_k, y_k) entry of every state block.
        let mut p_colptr = vec![0usize];
        let mut p_rowval = Vec::new();
        let mut p_diag_pos = vec![0; layout.nv];
        let mut p_off_pos = vec![0; layout.n + 1];
        let mut p_tu_pos = vec![[0; 4]; layout.n];
        for c in 0..layout.nv {
            if c % 7 == 1 {
                p_off_pos[c / 7] = p_rowval.len();
                p_rowval.push(c - 1);
            }
            if c % 7 >= 3 {
                // u_k,j's column holds the (theta_k, u_k,j) entry (theta_k is column 7k + 2).
                p_tu_pos[c / 7][c % 7 - 3] = p_rowval.len();
                p_rowval.push(7 * (c / 7) + 2);
            }
            p_diag_pos[c] = p_rowval.len();
            p_rowval.push(c);
            p_colptr.push(p_rowval.len());
        }
        let mut p_csc = vec![0.0; p_rowval.len()];
        for c in 0..layout.nv {
            p_csc[p_diag_pos[c]] = p_diag[c];
        }
        let p = CscMatrix::new(layout.nv, layout.nv, p_colptr, p_rowval, p_csc.clone());
        let cones = [
            SupportedConeT::ZeroConeT(layout.n_eq),
            SupportedConeT::NonnegativeConeT(layout.m - layout.n_eq),
        ];
        let settings: DefaultSettings<f64> = DefaultSettingsBuilder::default()
            .verbose(false)
            .presolve_enable(false)
            .input_sparse_dropzeros(false)
            .max_iter(max_iter)
            .tol_gap_abs(tol)
            .tol_gap_rel(tol)
            .tol_feas(tol)
            .iterative_refinement_enable(iterative_refinement)
            .build()
            .map_err(|e| format!("clarabel settings: {e}"))?;
        let solver =
            DefaultSolver::new(&p, &q, &a, &b, &cones, settings).map_err(|e| format!("clarabel setup: {e}"))?;
        if !solver.is_data_update_allowed() {
            return Err("clarabel does not allow in-place data updates for this problem".into());
        }
        Ok(Self {
            layout,
            a_vals,
            a_perm,
            a_coords: coords,
            a_csc,
            b,
            q,
            p_xy: vec![[0.0; 3]; p_off_pos.len()],
            p_tu: vec![[0.0; 5]; p_tu_pos.len()],
            p_diag,
            p_csc,
            p_diag_pos,
            p_off_pos,
            p_tu_pos,
            solver,
        })
    }

    /// (row, col) of every A entry in logical order.
    fn pattern(l: &Layout) -> Vec<(usize, usize)> {
        let mut v = Vec::with_capacity(3 + DYN_ENTRIES * l.n + 8 * l.n + 2 * l.n * l.slots);
        for i in 0..3 {
            v.push((i, l.xcol(0) + i));
        }
        for k in 0..l.n {
            let r0 = l.row_dyn(k);
            for i in 0..3 {
                v.push((r0 + i, l.xcol(k + 1) + i));
            }
            for (i, j) in A_PATTERN {
                v.push((r0 + i, l.xcol(k) + j));
            }
            for i in 0..3 {
                for j in 0..4 {
                    v.push((r0 + i, l.ucol(k) + j));
                }
            }
        }
        for k in 0..l.n {
            let r0 = l.row_bounds(k);
            for i in 0..4 {
                v.push((r0 + i, l.ucol(k) + i));
            }
            for i in 0..4 {
                v.push((r0 + 4 + i, l.ucol(k) + i));
            }
        }
        for k in 1..=l.n {
            for s in 0..l.slots {
                let r = l.row_obs(k, s);
                v.push((r, l.xcol(k)));
                v.push((r, l.xcol(k) + 1));
            }
        }
        v
    }

    /// Fills the constant entries of A (identities, input-bound signs) and placeholder unit
    /// normals in the obstacle slots, so that Clarabel's equilibration, computed once at set-up,
    /// sees representative magnitudes. Returns `(a_vals, b)` sized for `layout`.
    pub fn pattern_values(layout: &Layout, u_min: f64, u_max: f64) -> (Vec<f64>, Vec<f64>) {
        let mut a = vec![0.0; Self::pattern(layout).len()];
        let mut b = vec![0.0; layout.m];
        for v in a.iter_mut().take(3) {
            *v = 1.0;
        }
        for k in 0..layout.n {
            let e = Self::dyn_entry(k);
            for i in 0..3 {
                a[e + i] = 1.0;
                a[e + 3 + i] = -1.0; // A_k diagonal, refreshed each iteration
            }
            let e = Self::bounds_entry(layout, k);
            let r0 = layout.row_bounds(k);
            for i in 0..4 {
                a[e + i] = 1.0;
                a[e + 4 + i] = -1.0;
                b[r0 + i] = u_max;
                b[r0 + 4 + i] = -u_min;
            }
        }
        for k in 1..=layout.n {
            for s in 0..layout.slots {
                let e = Self::obs_entry(layout, k, s);
                a[e] = -std::f64::consts::FRAC_1_SQRT_2;
                a[e + 1] = -std::f64::consts::FRAC_1_SQRT_2;
                b[layout.row_obs(k, s)] = 1.0;
            }
        }
        (a, b)
    }

    /// Writes the input-bound right-hand sides.
    pub fn set_bounds(&mut self, u_min: f64, u_max: f64) {
        for k in 0..self.layout.n {
            let r0 = self.layout.row_bounds(k);
            for i in 0..4 {
                self.b[r0 + i] = u_max;
                self.b[r0 + 4 + i] = -u_min;
            }
        }
    }

    /// Pushes the cost Hessian (base diagonal plus the (x, y) and (theta, u) corrections) to
    /// the solver.
    pub fn push_p(&mut self) -> Result<(), String> {
        for (c, &pos) in self.p_diag_pos.iter().enumerate() {
            self.p_csc[pos] = self.p_diag[c];
        }
        for (k, &off) in self.p_off_pos.iter().enumerate() {
            let [xx, xy, yy] = self.p_xy[k];
            let col = 7 * k;
            self.p_csc[self.p_diag_pos[col]] += xx;
            self.p_csc[self.p_diag_pos[col + 1]] += yy;
            self.p_csc[off] = xy;
        }
        for (k, pos) in self.p_tu_pos.iter().enumerate() {
            let c = self.p_tu[k];
            self.p_csc[self.p_diag_pos[7 * k + 2]] += c[0];
            for j in 0..4 {
                self.p_csc[pos[j]] = c[1 + j];
            }
        }
        self.solver.update_P(&self.p_csc).map_err(|e| e.to_string())
    }

    /// `out += A' y` with the current `a_vals` (logical order).
    pub fn add_a_transpose_times(&self, y: &[f64], out: &mut [f64]) {
        for (&(row, col), v) in self.a_coords.iter().zip(&self.a_vals) {
            out[col] += v * y[row];
        }
    }

    /// The dual solution (multipliers, >= 0 on the inequality rows) of the last solve.
    pub fn z(&self) -> &[f64] {
        &self.solver.solution.z
    }

    /// Pushes A, b and q to the solver and solves. The primal solution is in [`Qp::x`].
    pub fn solve(&mut self) -> QpOutcome {
        for (i, &pos) in self.a_perm.iter().enumerate() {
            self.a_csc[pos] = self.a_vals[i];
        }
        if let Err(e) = self.solver.update_A(&self.a_csc) {
            return QpOutcome::Numerical(format!("update_A: {e}"));
        }
        if let Err(e) = self.solver.update_b(&self.b) {
            return QpOutcome::Numerical(format!("update_b: {e}"));
        }
        if let Err(e) = self.solver.update_q(&self.q) {
            return QpOutcome::Numerical(format!("update_q: {e}"));
        }
        self.solver.solve();
        use clarabel::solver::SolverStatus as S;
        let sol = &self.solver.solution;
        match sol.status {
            S::Solved | S::AlmostSolved => {
                if sol.x.iter().all(|v| v.is_finite()) {
                    QpOutcome::Solved {
                        iterations: sol.iterations,
                    }
                } else {
                    QpOutcome::Numerical("QP solution is not finite".into())
                }
            }
            S::PrimalInfeasible | S::AlmostPrimalInfeasible => QpOutcome::Infeasible,
            S::MaxIterations | S::MaxTime => QpOutcome::IterationLimit,
            other => QpOutcome::Numerical(format!("clarabel status {other:?}")),
        }
    }

    /// The primal solution of the last solve.
    pub fn x(&self) -> &[f64] {
        &self.solver.solution.x
    }
}
