//! `AreErrorCodesPresent` (Nav2's condition, ID and ports): SUCCESS when `error_code` is one of
//! `error_codes_to_check` (`;`-separated integers), else FAILURE (also when `error_code` is
//! unset). The base of `WouldAControllerRecoveryHelp` and `WouldAPlannerRecoveryHelp`, which fix
//! the list.
//!
//! Usage in XML:
//! ```xml
//! <AreErrorCodesPresent error_code="{follow_path_error_code}" error_codes_to_check="104;105;106"/>
//! ```

use bt_runtime::ports::input_port;
use bt_runtime::{Factory, NodeStatus, PortSpec, TickContext, TickError};

use crate::types::IntListPort;
use crate::NavContext;

/// XML ID.
pub const ID: &str = "AreErrorCodesPresent";

/// Ports (Nav2's).
pub const PORTS: &[PortSpec] = &[
    input_port::<u16>("error_code").describe("The active error codes"),
    input_port::<IntListPort>("error_codes_to_check").describe("Error codes to check"),
];

/// SUCCESS when the node's `error_code` input is in `codes`.
pub fn error_code_in(ctx: &TickContext<'_>, codes: &[u16]) -> Result<NodeStatus, TickError> {
    Ok(match ctx.try_input::<u16>("error_code")? {
        Some(c) if codes.contains(&c) => NodeStatus::Success,
        _ => NodeStatus::Failure,
    })
}

/// The one port of the fixed-list variants (`WouldA...RecoveryHelp`).
pub const ERROR_CODE_PORT: &[PortSpec] = &[input_port::<u16>("error_code").describe("Error code")];

/// Registers condition `id`: SUCCESS when its `error_code` is in `codes`.
pub fn register_fixed_list(f: &mut Factory, id: &str, codes: &'static [u16]) {
    f.register_condition(
        id,
        ERROR_CODE_PORT,
        move |ctx: &mut TickContext<'_>| -> Result<NodeStatus, TickError> { error_code_in(ctx, codes) },
    );
}

/// Registers `AreErrorCodesPresent`.
pub fn register(f: &mut Factory, _cx: &NavContext) {
    f.register_condition(
        ID,
        PORTS,
        |ctx: &mut TickContext<'_>| -> Result<NodeStatus, TickError> {
            let codes: Vec<u16> = ctx
                .try_input::<IntListPort>("error_codes_to_check")?
                .unwrap_or_default()
                .0
                .into_iter()
                .filter_map(|c| u16::try_from(c).ok())
                .collect();
            error_code_in(ctx, &codes)
        },
    );
}
