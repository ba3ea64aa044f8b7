//! Nonlinear MPC of an omni-directional base (multiple shooting, SQP with Clarabel QPs) and the node serving `compute_path_to_pose` and `reach_pose`.

pub mod route;
