//! Services: a server whose loop never blocks on a reply ([`ServiceServer`]: a request stream and
//! a reply that returns at once, through the one reply function), and a client whose calls have a
//! timeout, are sent again while unanswered and never overlap ([`ServiceClient`]), so a lost or
//! timed-out request disables neither side: the next request is answered.

use crate::reply::reply_or_log;
use crate::runtime::{ClientOf, RuntimeError, ServerOf};
use futures::{Stream, StreamExt};
use interfaces::RosService;
use ros2_client::service::RmwRequestId;
use ros2_client::{Client, Message};
use std::time::{Duration, Instant};
use tokio::sync::Mutex;

/// A request without an answer after this long is sent again (until its deadline).
pub const RESEND_AFTER: Duration = Duration::from_millis(400);

/// Why [`call_resending`] gave no answer.
#[derive(Debug)]
pub(crate) enum CallError {
    /// No answer before the deadline.
    Timeout,
    /// The request could not be written.
    Write(String),
    /// The answer could not be read.
    Read(String),
}

/// Sends a request with `send()` (which writes it on `client` and returns its id and a tag), a
/// new one every [`RESEND_AFTER`] while unanswered, at most `timeout` in all; returns the
/// answered request's tag and the answer. A request written before the server's reader matched ours is lost on a
/// volatile topic, and ros2-client's service wait only sees our side: every client call that must
/// get through goes through here. Callers keep one call per client at a time (ros2-client's
/// concurrent calls on one client steal each other's responses).
pub(crate) async fn call_resending<Req, Resp, T>(
    client: &Client<Req, Resp>,
    timeout: Duration,
    mut send: impl FnMut() -> Result<(RmwRequestId, T), String>,
) -> Result<(T, Resp), CallError>
where
    Req: Message + Clone + 'static,
    Resp: Message + 'static,
{
    let deadline = Instant::now() + timeout;
    loop {
        let now = Instant::now();
        if now >= deadline {
            return Err(CallError::Timeout);
        }
        let (req_id, tag) = send().map_err(CallError::Write)?;
        let wait = (deadline - now).min(RESEND_AFTER);
        match tokio::time::timeout(wait, client.async_receive_response(req_id)).await {
            Ok(Ok(r)) => return Ok((tag, r)),
            Ok(Err(e)) => return Err(CallError::Read(e.to_string())),
            Err(_) => continue,
        }
    }
}

/// The id of a received request, to answer it with [`ServiceServer::reply`].
pub type RequestId = RmwRequestId;

/// A service server of service `S`.
pub struct ServiceServer<S: RosService> {
    server: ServerOf<S>,
    name: String,
}

impl<S: RosService> std::fmt::Debug for ServiceServer<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ServiceServer").field("name", &self.name).finish()
    }
}

impl<S: RosService> ServiceServer<S> {
    /// Wraps a ros2-client server (from [`crate::NodeRuntime::service_server`]).
    pub(crate) fn new(server: ServerOf<S>, name: String) -> Self {
        ServiceServer { server, name }
    }

    /// The resolved service name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Every request, in arrival order (unreadable ones are logged and skipped). Never ends.
    pub fn requests(&self) -> impl Stream<Item = (RequestId, S::Request)> + '_ {
        self.server.receive_request_stream().filter_map(move |r| async move {
            match r {
                Ok(x) => Some(x),
                Err(e) => {
                    tracing::warn!("{}: unreadable request dropped: {e}", self.name);
                    None
                }
            }
        })
    }

    /// Answers request `id`; returns at once (a reply that cannot be written is logged).
    pub fn reply(&self, id: RequestId, response: S::Response) {
        reply_or_log(&self.server, id, response, &self.name);
    }
}

/// A service client of service `S`.
pub struct ServiceClient<S: RosService> {
    client: ClientOf<S>,
    name: String,
    one_call: Mutex<()>,
}

impl<S: RosService> std::fmt::Debug for ServiceClient<S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ServiceClient").field("name", &self.name).finish()
    }
}

impl<S: RosService> ServiceClient<S> {
    /// Wraps a ros2-client client (from [`crate::NodeRuntime::service_client`]).
    pub(crate) fn new(client: ClientOf<S>, name: String) -> Self {
        ServiceClient {
            client,
            name,
            one_call: Mutex::new(()),
        }
    }

    /// The resolved service name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// ros2-client's client (graph waits).
    pub fn raw(&self) -> &ClientOf<S> {
        &self.client
    }

    /// Calls the service: the request is sent again every [`RESEND_AFTER`] while unanswered, at
    /// most `timeout` in all. Calls on one client run one at a time.
    pub async fn call(&self, request: S::Request, timeout: Duration) -> Result<S::Response, RuntimeError> {
        let _one = self.one_call.lock().await;
        let send = || {
            self.client
                .send_request(request.clone())
                .map(|id| (id, ()))
                .map_err(|e| e.to_string())
        };
        match call_resending(&self.client, timeout, send).await {
            Ok(((), r)) => Ok(r),
            Err(CallError::Timeout) => Err(RuntimeError::Timeout {
                what: format!("{} response", self.name),
                after: timeout,
            }),
            Err(CallError::Write(reason)) => Err(RuntimeError::Call {
                what: format!("{} request", self.name),
                reason,
            }),
            Err(CallError::Read(reason)) => Err(RuntimeError::Call {
                what: format!("{} response", self.name),
                reason,
            }),
        }
    }
}
