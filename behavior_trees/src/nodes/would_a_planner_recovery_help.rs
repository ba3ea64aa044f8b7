//! `WouldAPlannerRecoveryHelp` (Nav2's condition, ID and port): SUCCESS when `error_code` is a
//! planning failure a recovery can fix (Nav2's list: ComputePathToPose `UNKNOWN` 200,
//! `NO_VALID_PATH` 208, `TIMEOUT` 207 and ComputePathThroughPoses `UNKNOWN` 300, `TIMEOUT` 307,
//! `NO_VALID_PATH` 308), else FAILURE.
//!
//! Usage in XML:
//! ```xml
//! <Sequence>
//!   <WouldAPlannerRecoveryHelp error_code="{compute_path_error_code}"/>
//!   <ClearEntireCostmap service_name="global_costmap/clear_entirely_global_costmap"/>
//! </Sequence>
//! ```

use bt_runtime::Factory;
use interfaces::nav2_msgs::{ComputePathThroughPosesResult as T, ComputePathToPoseResult as P};

use crate::nodes::are_error_codes_present::register_fixed_list;
use crate::NavContext;

/// XML ID.
pub const ID: &str = "WouldAPlannerRecoveryHelp";

/// The codes a recovery may help with (Nav2's).
pub const CODES: &[u16] = &[
    P::UNKNOWN,
    P::NO_VALID_PATH,
    P::TIMEOUT,
    T::UNKNOWN,
    T::TIMEOUT,
    T::NO_VALID_PATH,
];

/// Registers `WouldAPlannerRecoveryHelp`.
pub fn register(f: &mut Factory, _cx: &NavContext) {
    register_fixed_list(f, ID, CODES);
}
