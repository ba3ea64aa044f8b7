//! `cmd_vel` both ways, of the type Nav2's `enable_stamped_cmd_vel` chooses: geometry_msgs/Twist
//! (false) or geometry_msgs/TwistStamped (true, header stamped with the node clock and the
//! frame the node's parameter names). One publisher ([`CmdVelPublisher`]) for every node that
//! commands velocity, one reader ([`CmdVelSubscription`]) for every node that follows it; both
//! reliable depth 10, as Nav2's controller server, teleop_twist_keyboard and `ros2 topic pub`.

use crate::clock::RosClock;
use crate::qos;
use crate::runtime::{NodeRuntime, RuntimeError};
use futures::{Stream, StreamExt};
use interfaces::geometry_msgs::{Twist, TwistStamped};
use interfaces::std_msgs::Header;
use ros2_client::{Publisher, Subscription};

/// Nav2's name of the Twist / TwistStamped switch, on every node that publishes or reads cmd_vel.
pub const ENABLE_STAMPED_CMD_VEL: &str = "enable_stamped_cmd_vel";

enum Writer {
    Plain(Publisher<Twist>),
    Stamped(Publisher<TwistStamped>),
}

/// A `cmd_vel` publisher of the type chosen at start-up.
pub struct CmdVelPublisher {
    writer: Writer,
    clock: RosClock,
    frame: String,
}

impl std::fmt::Debug for CmdVelPublisher {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CmdVelPublisher")
            .field("stamped", &self.is_stamped())
            .field("frame", &self.frame)
            .finish()
    }
}

impl CmdVelPublisher {
    /// A publisher on `topic`; `stamped` = `enable_stamped_cmd_vel`; `frame` = the header frame
    /// of stamped commands (the robot base frame).
    pub fn new(rt: &mut NodeRuntime, topic: &str, stamped: bool, frame: &str) -> Result<Self, RuntimeError> {
        let writer = if stamped {
            Writer::Stamped(rt.publisher::<TwistStamped>(topic, qos::default())?)
        } else {
            Writer::Plain(rt.publisher::<Twist>(topic, qos::default())?)
        };
        Ok(CmdVelPublisher {
            writer,
            clock: rt.clock(),
            frame: frame.to_string(),
        })
    }

    /// Whether it publishes TwistStamped.
    pub fn is_stamped(&self) -> bool {
        matches!(self.writer, Writer::Stamped(_))
    }

    /// The type name for logs (`Twist` / `TwistStamped`).
    pub fn type_name(&self) -> &'static str {
        if self.is_stamped() {
            "TwistStamped"
        } else {
            "Twist"
        }
    }

    /// Publishes `twist` (never waits; a failure is logged).
    pub fn publish(&self, twist: Twist) {
        // Display only: the error carries the whole message (see the notes on ros2-client).
        let sent = match &self.writer {
            Writer::Plain(p) => p.publish(twist).map_err(|e| e.to_string()),
            Writer::Stamped(p) => p
                .publish(TwistStamped {
                    header: Header::new(self.clock.now(), self.frame.as_str()),
                    twist,
                })
                .map_err(|e| e.to_string()),
        };
        if let Err(e) = sent {
            tracing::warn!("cmd_vel not published: {e}");
        }
    }

    /// Publishes a zero command.
    pub fn publish_zero(&self) {
        self.publish(Twist::default());
    }
}

enum Reader {
    Plain(Subscription<Twist>),
    Stamped(Subscription<TwistStamped>),
}

/// A `cmd_vel` reader of the type chosen at start-up.
pub struct CmdVelSubscription {
    reader: Reader,
}

impl std::fmt::Debug for CmdVelSubscription {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CmdVelSubscription")
            .field("stamped", &matches!(self.reader, Reader::Stamped(_)))
            .finish()
    }
}

/// One received command: the twist and, for TwistStamped, its header.
pub type CmdVelSample = (Option<Header>, Twist);

impl CmdVelSubscription {
    /// A reader on `topic`; `stamped` = `enable_stamped_cmd_vel`.
    pub fn new(rt: &mut NodeRuntime, topic: &str, stamped: bool) -> Result<Self, RuntimeError> {
        let reader = if stamped {
            Reader::Stamped(rt.subscription::<TwistStamped>(topic, qos::default())?)
        } else {
            Reader::Plain(rt.subscription::<Twist>(topic, qos::default())?)
        };
        Ok(CmdVelSubscription { reader })
    }

    /// Every command as it arrives (read errors as `Err` with the reason).
    pub fn stream(&self) -> impl Stream<Item = Result<CmdVelSample, String>> + Send + '_ {
        match &self.reader {
            Reader::Plain(s) => s
                .async_stream()
                .map(|r| r.map(|(t, _)| (None, t)).map_err(|e| e.to_string()))
                .boxed(),
            Reader::Stamped(s) => s
                .async_stream()
                .map(|r| r.map(|(t, _)| (Some(t.header), t.twist)).map_err(|e| e.to_string()))
                .boxed(),
        }
    }
}
