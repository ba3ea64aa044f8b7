//! Nonlinear MPC of an omni-directional (mecanum) base: multiple shooting, SQP with Clarabel QPs
//! (the core has no ROS; the node is in `node/`, feature `node`; scenario-file constructors need
//! feature `scenario`).
//!
//! # The OCP (Bernardo et al. 2023, Eqs. 16-22)
//!
//! State `x = [x, y, theta]` (world frame, m, m, rad), input `u` = the four wheel speeds FL, FR,
//! RL, RR (rad/s, order and signs of [`mecanum_base::kinematics`]). Model
//! `dx/dt = Rz(theta) J u` with `J` = [`mecanum_base::MecanumGeometry::forward_matrix`], discretised
//! by forward Euler `x_{k+1} = x_k + dt f(x_k, u_k)` (default, as the paper's CasADi code) or RK4
//! ([`Integrator`]). Multiple shooting over `z = [x_0, u_0, x_1, u_1, ..., u_{N-1}, x_N]`:
//!
//! ```text
//! min  sum_{k=0}^{N-1} e_k'Q e_k + u_k'R u_k  +  e_N'P e_N,   e_k = x_k - g
//! s.t. x_0 = x_measured
//!      x_{k+1} = F(x_k, u_k)                                  k = 0..N-1
//!      u_min <= u_k <= u_max                                  k = 0..N-1
//!      |p_k - c_j| >= robot_radius + radius_j   (circles)     k = 1..N
//!      |p_k - l_j| >= safety_radius             (laser points) k = 1..N
//! ```
//!
//! Each keep-out radius also gets `obstacle_margin_m` (circles) and, with
//! `continuous_time_clearance` (default), the growth that keeps the executed path clear between
//! the samples ([`NmpcSettings::continuous_time_clearance`]). [`Nmpc::step_tracking`] replaces
//! the goal by a time-parameterised reference (states r_k and inputs v_k: stage cost
//! `(x_k - r_k)'Q(x_k - r_k) + (u_k - v_k)'R(u_k - v_k)`), e.g. a route followed at the wheel
//! limit ([`PathReference`]).
//!
//! Yaw: the goal yaw is unwrapped next to the measured yaw, `g_theta = theta_0 +
//! wrap(goal_theta - theta_0)` with [`wrap_angle`] into `[-pi, pi]`, so the tracking error is the
//! wrapped error at x_0 and continuous along the plan: the robot turns the short way. The plan's yaw
//! is kept continuous (shifted by a multiple of 2 pi to match the measured yaw).
//!
//! # The SQP
//!
//! Each SQP iteration linearises at the current plan: the dynamics
//! `x_{k+1} = A_k x_k + B_k u_k + c_k`, and for each predicted state
//! the `obstacle_slots_per_stage` (K) obstacles with the smallest gap at that state, each as its
//! tangent half-plane `n . p_k >= d + n . c` with `n` the unit vector from the centre to the
//! linearisation point. `|p - c|` is convex, so the half-plane lies inside the feasible set:
//! every QP iterate keeps clear of every obstacle it constrains (the K nearest per state; with
//! K >= 4, the default, no violation of any circle shows in the paper scenarios). Obstacles whose
//! gap from the measured position exceeds
//! `r * max|u| * N * dt + reach_margin_m` are dropped first (unreachable within the horizon).
//! Unused slots get the row `0 <= 1`, so the QP's sparsity pattern stays fixed and one Clarabel
//! solver is kept and updated in place (`update_A/b/q`, `update_P` on retuning); the QP has
//! min(K, obstacles in reach) slots per state (sim1: 1), rebuilt when that number changes.
//! QP Hessian: the cost's own (2Q, 2R, 2P; Gauss-Newton for the dynamics) plus, with
//! `obstacle_curvature` (default on), the curvature of the obstacle constraints weighted by the
//! previous QP's multipliers, `-lambda (I - n n') / |p - c|`, kept positive definite and centred
//! at the linearisation point (so it changes the iteration count, not the solution).
//! With `dynamics_curvature` (default on) the dynamics' own curvature in (theta_k, u_k), weighted
//! by the previous QP's multipliers, is added the same way (a Newton-type SQP instead of
//! Gauss-Newton where the robot turns while driving).
//! Full steps, no line search. [`SqpMode::Converged`] (the default, used by the offline runner
//! `omninav sim` and the CasADi comparison) iterates until max |change| <= `sqp_tolerance`
//! (1e-2 by default), or until the new iterate is a KKT point of the OCP to `sqp_kkt_tolerance`
//! (dynamics defect and the Lagrangian's gradient with the QP's multipliers, scaled by the cost
//! Hessian: the next step's size, estimated without solving its QP), or `max_sqp_iterations`
//! (20; then [`StepStatus::NotConverged`]);
//! [`SqpMode::RealTimeIteration`] does one QP per control step.
//!
//! Settings can be changed live ([`Nmpc::set_settings`]): weights and limits are written into the
//! kept solver; a new horizon, slot count or QP setting rebuilds it once. [`Nmpc`] is `Send`.
//!
//! Warm start: the previous plan shifted by one step (the last input repeated, the last state
//! propagated with it; the obstacle multipliers shifted likewise); cold start: the measured state
//! held with zero input. Call [`Nmpc::step`] once per `dt_s`. (Clarabel is an interior-point
//! solver; it starts each QP from its own default point.)
//!
//! # Failures
//!
//! [`Nmpc::step`] never panics. A rejected input or a failed QP gives
//! [`StepStatus::Fallback`] with the [`SolveError`] and a safe command: the shifted previous plan
//! while it lasts (N steps after the last success), then zero.
//!
//! # Example
//!
//! ```
//! use nmpc_controller::{Nmpc, NmpcSettings, Obstacles, Circle, plant_step};
//! use mecanum_base::MecanumGeometry;
//! let g = MecanumGeometry::PAPER;
//! let s = NmpcSettings::default();
//! let mut nmpc = Nmpc::new(s.clone(), g).unwrap();
//! let obstacles = Obstacles { circles: vec![Circle { x_m: 1.0, y_m: 0.0, radius_m: 1.0 }], points: vec![] };
//! let mut x = [0.23, -1.37, 0.0];
//! for _ in 0..3 {
//!     let r = nmpc.step(x, [2.52, 0.79, 0.0], &obstacles);
//!     assert!(r.status.has_plan());
//!     x = plant_step(&g, s.integrator, s.dt_s, &x, &r.command_rad_s);
//! }
//! ```

#![warn(missing_docs)]

mod controller;
pub mod model;
mod obstacles;
pub mod path_reference;
mod qp;
pub mod settings;

pub use controller::{Nmpc, SolveError, StepResult, StepStatus};
pub use mecanum_base::point_segment_distance;
pub use model::{dynamics, plant_step, stage_cost, state_error, terminal_cost, wrap_angle};
pub use obstacles::{Circle, Obstacles};
pub use path_reference::{HorizonReference, PathReference, PathReferenceError};
pub use settings::{Integrator, NmpcSettings, SettingsError, SqpMode};
#[cfg(feature = "node")]
pub mod node;
pub mod route;
