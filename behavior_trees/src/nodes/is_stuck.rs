//! `IsStuck` (Nav2's condition and ID, no ports): SUCCESS when the robot's forward acceleration
//! between the two latest odometry samples is below Nav2's brake limit, -10 m/s² (it hit
//! something hard), else FAILURE. The samples are those the navigator records in
//! [`crate::NavState::record_velocity`]; like Nav2's, nothing is computed before the third one.
//!
//! Usage in XML:
//! ```xml
//! <Fallback>
//!   <Inverter><IsStuck/></Inverter>
//!   <BackUp backup_dist="0.3" backup_speed="0.1"/>
//! </Fallback>
//! ```

use bt_runtime::{Factory, NodeStatus, TickContext, TickError};

use crate::NavContext;

/// XML ID.
pub const ID: &str = "IsStuck";

/// Nav2's brake acceleration limit (m/s²): a harder deceleration means stuck.
pub const BRAKE_ACCEL_LIMIT_M_S2: f64 = -10.0;

/// Registers `IsStuck`.
pub fn register(f: &mut Factory, cx: &NavContext) {
    let state = cx.state.clone();
    f.register_condition(
        ID,
        &[],
        move |ctx: &mut TickContext<'_>| -> Result<NodeStatus, TickError> {
            match state.accel_x_m_s2() {
                Some(a) if a < BRAKE_ACCEL_LIMIT_M_S2 => {
                    tracing::debug!("{}: robot got stuck (acceleration {a:.2} m/s²)", ctx.path());
                    Ok(NodeStatus::Success)
                }
                _ => Ok(NodeStatus::Failure),
            }
        },
    );
}
