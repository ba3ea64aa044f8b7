//! DDS domain ids for private runs on loopback (`omninav demo`, tests): a random free domain.

use crate::runtime::RuntimeError;

/// The lowest domain [`pick_domain_id`] hands out (below: fixed test domains).
pub const PRIVATE_DOMAINS_FROM: u16 = 140;
/// The highest valid ROS 2 domain id.
pub const MAX_DOMAIN_ID: u16 = 232;

/// A DDS domain id for a private run: `ROS_DOMAIN_ID` when set (and valid), else a random one in
/// [`PRIVATE_DOMAINS_FROM`]..=[`MAX_DOMAIN_ID`] whose participant-0 unicast discovery port on
/// 127.0.0.1 is free (nobody else there).
pub fn pick_domain_id() -> Result<u16, RuntimeError> {
    if let Ok(v) = std::env::var("ROS_DOMAIN_ID") {
        if !v.trim().is_empty() {
            return match v.trim().parse::<u16>() {
                Ok(d) if d <= MAX_DOMAIN_ID => Ok(d),
                _ => Err(RuntimeError::Env {
                    var: "ROS_DOMAIN_ID",
                    value: v,
                    reason: format!("must be an integer in [0, {MAX_DOMAIN_ID}]"),
                }),
            };
        }
    }
    let span = u64::from(MAX_DOMAIN_ID - PRIVATE_DOMAINS_FROM + 1);
    let seed = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| u64::from(d.subsec_nanos()))
        ^ u64::from(std::process::id());
    for i in 0..span {
        let offset = u16::try_from((seed + i * 37) % span).unwrap_or(0);
        let d = PRIVATE_DOMAINS_FROM + offset;
        if domain_looks_free(d) {
            return Ok(d);
        }
    }
    Err(RuntimeError::Env {
        var: "ROS_DOMAIN_ID",
        value: String::new(),
        reason: format!("no free domain in [{PRIVATE_DOMAINS_FROM}, {MAX_DOMAIN_ID}]: set ROS_DOMAIN_ID"),
    })
}

/// True when the RTPS unicast discovery port of participant 0 on `domain` (7400 + 250 d + 10)
/// can be bound on 127.0.0.1, i.e. no participant of that domain runs on this host.
pub fn domain_looks_free(domain: u16) -> bool {
    let port = 7400 + 250 * u32::from(domain) + 10;
    u16::try_from(port)
        .ok()
        .is_some_and(|p| std::net::UdpSocket::bind(("127.0.0.1", p)).is_ok())
}
