//! The one way a node answers a request: every service reply, goal response, cancel response
//! and action result of every omninav node is written by `send_reply`. It never waits for the
//! requester (a write that cannot go out is logged and dropped; the requester's timeout and
//! resend cover it), so no server loop can block on a reply. (Replies larger than a datagram
//! reach Fast DDS peers through [`crate::rtps_repair`], below every writer.)

use ros2_client::service::RmwRequestId;
use ros2_client::{Message, Server};

/// A reply that could not be written.
#[derive(Debug, Clone, thiserror::Error)]
#[error("{what}: reply not sent: {reason}")]
pub struct ReplyError {
    /// What was answered (`/nmpc_controller/get_parameters`, `navigate_to_pose result`).
    pub what: String,
    /// The writer's reason.
    pub reason: String,
}

/// Writes `response` for request `id` on `server`; `what` names the service in the error.
pub(crate) fn send_reply<Req, Resp>(
    server: &Server<Req, Resp>,
    id: RmwRequestId,
    response: Resp,
    what: &str,
) -> Result<(), ReplyError>
where
    Req: Message + 'static,
    Resp: Message + 'static,
{
    // Display only: a write error may carry the message (see the notes on ros2-client).
    server.send_response(id, response).map_err(|e| ReplyError {
        what: what.to_string(),
        reason: e.to_string(),
    })
}

/// [`send_reply`], logging a failure at warn level instead of returning it.
pub(crate) fn reply_or_log<Req, Resp>(server: &Server<Req, Resp>, id: RmwRequestId, response: Resp, what: &str)
where
    Req: Message + 'static,
    Resp: Message + 'static,
{
    if let Err(e) = send_reply(server, id, response, what) {
        tracing::warn!("{e}");
    }
}
