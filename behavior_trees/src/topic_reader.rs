//! [`LatestOnTopic<M>`]: a node's subscription read without blocking the tick. The node names the
//! topic (from a port or a parameter) on each activation; a new name replaces the subscription,
//! as Nav2's selector nodes and `GoalUpdater` do. Each tick drains what arrived and keeps the
//! newest message (Nav2's `callback_group_executor_.spin_some()` followed by the last callback).

use interfaces::RosMessage;
use ros_node::qos::QosProfile;
use ros_node::{RuntimeError, Subscription};

use crate::ros::RosLink;

/// A subscription to one topic and the newest message seen on it.
pub struct LatestOnTopic<M: RosMessage> {
    ros: Option<RosLink>,
    sub: Option<(String, Subscription<M>)>,
}

impl<M: RosMessage> LatestOnTopic<M> {
    /// A reader subscribing through `ros` (`None`: never subscribes, never yields a message).
    pub fn new(ros: Option<RosLink>) -> Self {
        LatestOnTopic { ros, sub: None }
    }

    /// Subscribes to `topic` with `qos` unless already subscribed to that name. Without a ROS
    /// link it does nothing.
    pub fn ensure(&mut self, topic: &str, qos: QosProfile) -> Result<(), RuntimeError> {
        if self.sub.as_ref().is_some_and(|(t, _)| t == topic) {
            return Ok(());
        }
        let Some(ros) = &self.ros else {
            return Ok(());
        };
        let sub = ros.with_runtime(|rt| rt.subscription::<M>(topic, qos))??;
        self.sub = Some((topic.to_string(), sub));
        Ok(())
    }

    /// The newest message among those that arrived since the previous call; `None` when none did.
    pub fn take_newest(&mut self) -> Option<M> {
        let (topic, sub) = self.sub.as_ref()?;
        let mut newest = None;
        loop {
            match sub.take() {
                Ok(Some((m, _))) => newest = Some(m),
                Ok(None) => return newest,
                Err(e) => {
                    tracing::warn!("reading {topic}: {e:?}");
                    return newest;
                }
            }
        }
    }
}
