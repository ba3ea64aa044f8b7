//! `WouldAControllerRecoveryHelp` (Nav2's condition, ID and port): SUCCESS when `error_code` is a
//! FollowPath failure a recovery can fix (Nav2's list: `UNKNOWN` 100, `PATIENCE_EXCEEDED` 104,
//! `FAILED_TO_MAKE_PROGRESS` 105, `NO_VALID_CONTROL` 106), else FAILURE.
//!
//! Usage in XML:
//! ```xml
//! <Sequence>
//!   <WouldAControllerRecoveryHelp error_code="{follow_path_error_code}"/>
//!   <ClearEntireCostmap service_name="local_costmap/clear_entirely_local_costmap"/>
//! </Sequence>
//! ```

use bt_runtime::Factory;
use interfaces::nav2_msgs::FollowPathResult as R;

use crate::nodes::are_error_codes_present::register_fixed_list;
use crate::NavContext;

/// XML ID.
pub const ID: &str = "WouldAControllerRecoveryHelp";

/// The codes a recovery may help with (Nav2's).
pub const CODES: &[u16] = &[
    R::UNKNOWN,
    R::PATIENCE_EXCEEDED,
    R::FAILED_TO_MAKE_PROGRESS,
    R::NO_VALID_CONTROL,
];

/// Registers `WouldAControllerRecoveryHelp`.
pub fn register(f: &mut Factory, _cx: &NavContext) {
    register_fixed_list(f, ID, CODES);
}
