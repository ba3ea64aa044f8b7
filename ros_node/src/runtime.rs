//! The node runtime every omninav node uses: one DDS Context per node (loopback-only when asked),
//! a ros2-client Node with Enhanced service mapping, the spinner on tokio, typed parameters served
//! through the ROS parameter services, our own clock following `/clock`, name resolution with
//! remaps for every endpoint, tracing set-up, timeouts and SIGINT/SIGTERM shutdown.

use crate::action_server::ActionServer;
use crate::clock::RosClock;
use crate::graph::wait_in_slices;
use crate::param_server::ParamServer;
use crate::qos;
use crate::service::{ServiceClient, ServiceServer};
use crate::shutdown::Shutdown;
use futures::StreamExt;
use interfaces::rosgraph_msgs::Clock;
use interfaces::{RosAction, RosMessage, RosService};
use params::{
    ArgsError, ConfigError, LogLevel, NameError, NameResolver, NodeParams, Override, ParamError, ParamSource,
    ParamValue, Params, RemapRule, RosArgs, YamlError,
};
use ros2_client::{
    ActionClient, Client, Context, Name, Node, NodeName, NodeOptions, Publisher, QosProfile, Server, ServiceMapping,
    Subscription,
};
use rustdds::DomainParticipantBuilder;
use std::future::Future;
use std::net::{IpAddr, Ipv4Addr};
use std::path::PathBuf;
use std::time::Duration;
use thiserror::Error;
use tokio::task::JoinHandle;

/// The action client of action `A`.
pub type ActionClientOf<A> = ActionClient<<A as RosAction>::Goal, <A as RosAction>::Result, <A as RosAction>::Feedback>;
/// The service server of service `S`.
pub type ServerOf<S> = Server<<S as RosService>::Request, <S as RosService>::Response>;
/// The service client of service `S`.
pub type ClientOf<S> = Client<<S as RosService>::Request, <S as RosService>::Response>;

/// Why a node could not start or an operation failed.
#[derive(Debug, Error)]
pub enum RuntimeError {
    /// Bad command line, parameter file, parameter value or name.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A bad environment variable.
    #[error("environment variable {var}={value:?}: {reason}")]
    Env {
        /// The variable.
        var: &'static str,
        /// Its value.
        value: String,
        /// Why it is refused.
        reason: String,
    },
    /// DDS / ros2-client refused to create something.
    #[error("{what}: {reason}")]
    Dds {
        /// What we tried to create.
        what: String,
        /// ros2-client's message.
        reason: String,
    },
    /// A program argument outside `--ros-args` (the node takes none).
    #[error("unexpected argument `{0}` (this node takes only --ros-args ...)")]
    UnexpectedArgument(String),
    /// Called outside a tokio runtime.
    #[error("NodeRuntime needs a tokio runtime (call it inside #[tokio::main] / Runtime::block_on)")]
    NoTokioRuntime,
    /// Something did not happen in time.
    #[error("timed out after {after:?}: {what}")]
    Timeout {
        /// What we waited for.
        what: String,
        /// How long.
        after: Duration,
    },
    /// A service or action call failed on the wire.
    #[error("{what}: {reason}")]
    Call {
        /// The call.
        what: String,
        /// ros2-client's message.
        reason: String,
    },
}

impl From<ParamError> for RuntimeError {
    fn from(e: ParamError) -> Self {
        RuntimeError::Config(e.into())
    }
}

impl From<NameError> for RuntimeError {
    fn from(e: NameError) -> Self {
        RuntimeError::Config(e.into())
    }
}

impl From<ArgsError> for RuntimeError {
    fn from(e: ArgsError) -> Self {
        RuntimeError::Config(e.into())
    }
}

impl From<YamlError> for RuntimeError {
    fn from(e: YamlError) -> Self {
        RuntimeError::Config(e.into())
    }
}

pub(crate) fn dds<E: std::fmt::Display>(what: impl Into<String>) -> impl FnOnce(E) -> RuntimeError {
    let what = what.into();
    move |e| RuntimeError::Dds {
        what,
        reason: e.to_string(),
    }
}

/// Everything needed to start one node. `NodeConfig::new` gives the test set-up (loopback, root namespace).
#[derive(Debug, Clone)]
pub struct NodeConfig {
    /// Node base name.
    pub name: String,
    /// Namespace (`/` = root).
    pub namespace: String,
    /// DDS domain (ROS_DOMAIN_ID).
    pub domain_id: u16,
    /// Bind discovery and data to 127.0.0.1 only.
    pub localhost_only: bool,
    /// Parameter files and `-p` values from the command line, in order.
    pub param_sources: Vec<ParamSource>,
    /// Extra overrides applied after `param_sources` (in-process start, tests).
    pub params: Vec<(String, ParamValue)>,
    /// Remap rules (first match wins).
    pub remaps: Vec<RemapRule>,
    /// Default log level (`--log-level`).
    pub log_level: Option<LogLevel>,
    /// Per-logger levels (`--log-level name:=level`), as tracing targets.
    pub logger_levels: Vec<(String, LogLevel)>,
    /// Publish log records on `/rosout`.
    pub enable_rosout: bool,
}

impl NodeConfig {
    /// A node in the root namespace on `domain_id`, loopback only, no overrides.
    pub fn new(name: &str, domain_id: u16) -> Self {
        NodeConfig {
            name: name.to_string(),
            namespace: "/".to_string(),
            domain_id,
            localhost_only: true,
            param_sources: Vec::new(),
            params: Vec::new(),
            remaps: Vec::new(),
            log_level: None,
            logger_levels: Vec::new(),
            enable_rosout: true,
        }
    }

    /// Sets the namespace.
    pub fn namespace(mut self, ns: &str) -> Self {
        self.namespace = ns.to_string();
        self
    }

    /// Adds a parameter override.
    pub fn param(mut self, name: &str, value: ParamValue) -> Self {
        self.params.push((name.to_string(), value));
        self
    }

    /// Adds a parameter file.
    pub fn params_file(mut self, path: impl Into<PathBuf>) -> Self {
        self.param_sources.push(ParamSource::File(path.into()));
        self
    }

    /// Adds a remap rule.
    pub fn remap(mut self, from: &str, to: &str) -> Self {
        self.remaps.push(RemapRule {
            node: None,
            from: from.to_string(),
            to: to.to_string(),
        });
        self
    }

    /// From the process command line (`args` **with** the program name first, as `std::env::args()`)
    /// and the environment (ROS_DOMAIN_ID, ROS_AUTOMATIC_DISCOVERY_RANGE, ROS_LOCALHOST_ONLY).
    /// Returns the config and the program's own (non-ROS) arguments.
    pub fn from_args(
        default_name: &str,
        args: impl IntoIterator<Item = String>,
    ) -> Result<(NodeConfig, Vec<String>), RuntimeError> {
        Self::from_args_env(default_name, args.into_iter().skip(1), |k| std::env::var(k).ok())
    }

    /// As [`NodeConfig::from_args`], with `args` **without** the program name and an explicit environment.
    pub fn from_args_env(
        default_name: &str,
        args: impl IntoIterator<Item = String>,
        env: impl Fn(&str) -> Option<String>,
    ) -> Result<(NodeConfig, Vec<String>), RuntimeError> {
        let ros = RosArgs::parse(args)?;
        let domain_id = match env("ROS_DOMAIN_ID").filter(|s| !s.trim().is_empty()) {
            None => 0,
            Some(v) => match v.trim().parse::<u16>() {
                Ok(d) if d <= 232 => d,
                _ => {
                    return Err(RuntimeError::Env {
                        var: "ROS_DOMAIN_ID",
                        value: v,
                        reason: "must be an integer in [0, 232]".into(),
                    })
                }
            },
        };
        let range = env("ROS_AUTOMATIC_DISCOVERY_RANGE").unwrap_or_default();
        let localhost_only = match range.trim().to_ascii_uppercase().as_str() {
            "LOCALHOST" | "OFF" => true,
            "" | "SUBNET" | "SYSTEM_DEFAULT" => env("ROS_LOCALHOST_ONLY").is_some_and(|v| v.trim() == "1"),
            _ => {
                return Err(RuntimeError::Env {
                    var: "ROS_AUTOMATIC_DISCOVERY_RANGE",
                    value: range,
                    reason: "must be one of SUBNET, LOCALHOST, OFF, SYSTEM_DEFAULT".into(),
                })
            }
        };
        let name = ros.node_name_for(default_name);
        let namespace = ros.namespace_for(default_name);
        let logger_levels = ros
            .log_levels
            .iter()
            .filter_map(|(l, v)| l.as_ref().map(|l| (l.replace('.', "::"), *v)))
            .collect();
        let cfg = NodeConfig {
            name,
            namespace,
            domain_id,
            localhost_only,
            param_sources: ros.params.clone(),
            params: Vec::new(),
            remaps: ros.remaps.clone(),
            log_level: ros.default_log_level(),
            logger_levels,
            enable_rosout: ros.rosout_logs.unwrap_or(true),
        };
        Ok((cfg, ros.user_args))
    }

    /// The parameter overrides for this node, `(name, value, origin)` in application order:
    /// matching sections of each file and matching `-p` values in command-line order, then `params`.
    pub fn collect_overrides(&self) -> Result<Vec<Override>, RuntimeError> {
        Ok(params::collect_overrides(
            &self.name,
            &self.namespace,
            &self.param_sources,
            &self.params,
        )?)
    }
}

/// Sets up the tracing subscriber once per process: `RUST_LOG` if set, else `level` (default info)
/// with rustdds at error and ros2-client at warn, plus per-logger levels.
pub fn init_tracing(level: Option<LogLevel>, logger_levels: &[(String, LogLevel)]) {
    use tracing_subscriber::EnvFilter;
    let filter = match std::env::var("RUST_LOG") {
        Ok(s) if !s.is_empty() => EnvFilter::new(s),
        _ => {
            let mut spec = format!(
                "{},rustdds=error,ros2_client=warn",
                level.map_or("info", |l| l.as_filter())
            );
            for (target, l) in logger_levels {
                spec.push_str(&format!(",{target}={}", l.as_filter()));
            }
            EnvFilter::new(spec)
        }
    };
    // Err only when a subscriber is already installed (several nodes in one process): fine.
    // Logs go to stderr, as rcutils' console output does, so stdout stays the program's own.
    let _ = tracing_subscriber::fmt()
        .with_env_filter(filter)
        .with_target(true)
        .with_writer(std::io::stderr)
        .try_init();
}

/// One running node. Create it inside a tokio runtime; drop it to leave the graph.
pub struct NodeRuntime {
    // Field order = drop order: tasks and node before the context.
    param_task: JoinHandle<()>,
    clock_task: JoinHandle<()>,
    spinner_task: JoinHandle<()>,
    node: Node,
    context: Context,
    names: NameResolver,
    clock: RosClock,
    shutdown: Shutdown,
    config: NodeConfig,
}

impl std::fmt::Debug for NodeRuntime {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NodeRuntime")
            .field("node", &self.fully_qualified_name())
            .field("domain", &self.config.domain_id)
            .finish()
    }
}

impl NodeRuntime {
    /// A node from the process command line and environment (see [`NodeConfig::from_args`]);
    /// also sets up tracing and SIGINT/SIGTERM -> [`NodeRuntime::shutdown`].
    /// Returns the runtime, its typed parameters and the program's own arguments.
    pub fn from_args<P: NodeParams>(
        default_name: &str,
        args: impl IntoIterator<Item = String>,
    ) -> Result<(NodeRuntime, Params<P>, Vec<String>), RuntimeError> {
        let (cfg, user) = NodeConfig::from_args(default_name, args)?;
        init_tracing(cfg.log_level, &cfg.logger_levels);
        let (rt, params) = NodeRuntime::new::<P>(cfg)?;
        rt.shutdown
            .trigger_on_signals()
            .map_err(dds("installing the SIGINT/SIGTERM handler"))?;
        Ok((rt, params, user))
    }

    /// A node from an explicit config (tests, in-process start). Must run inside a tokio runtime.
    /// Parameters: defaults of `P`, then the config's overrides; unknown keys and bad values are errors.
    pub fn new<P: NodeParams>(config: NodeConfig) -> Result<(NodeRuntime, Params<P>), RuntimeError> {
        let handle = tokio::runtime::Handle::try_current().map_err(|_| RuntimeError::NoTokioRuntime)?;
        // The two repairs of rustdds 0.15.1 every participant needs (see their modules).
        crate::rtps_repair::ensure_linked();
        crate::eintr_guard::ensure_linked();
        let names = NameResolver::new(&config.name, &config.namespace, config.remaps.clone())?;
        let overrides = config.collect_overrides()?;
        let params = Params::<P>::with_overrides(&overrides)?;
        let mut use_sim_time = false;
        for (name, value, origin) in &overrides {
            if name == "use_sim_time" {
                match value {
                    ParamValue::Boolean(b) => use_sim_time = *b,
                    other => {
                        return Err(ParamError::Type {
                            name: format!("use_sim_time (from {origin})"),
                            expected: "bool".into(),
                            got: other.describe(),
                        }
                        .into())
                    }
                }
            }
        }
        let clock = RosClock::new(use_sim_time);

        let mut builder = DomainParticipantBuilder::new(config.domain_id);
        if config.localhost_only {
            builder = builder.with_only_networks([IpAddr::V4(Ipv4Addr::LOCALHOST)]);
        }
        let participant = builder
            .build()
            .map_err(dds(format!("DDS participant on domain {}", config.domain_id)))?;
        let context = Context::from_domain_participant(participant).map_err(dds("ROS context"))?;

        // Parameter services are ours (crate::param_server), not ros2-client's.
        let options = NodeOptions::new()
            .enable_rosout(config.enable_rosout)
            .start_parameter_services(false);
        let node_name = NodeName::new(names.namespace(), names.node_name()).map_err(dds("node name"))?;
        let mut node = context
            .new_node(node_name, options)
            .map_err(dds(format!("node {}", names.fully_qualified_node_name())))?;
        params.mark_started();
        let fqn = names.fully_qualified_node_name();
        let param_server = ParamServer::new(&mut node, &context, &fqn, params.clone(), clock.clone())?;
        let param_task = handle.spawn(param_server.run());

        let spinner = node.spinner().map_err(dds("spinner"))?;
        let spinner_task = handle.spawn(async move {
            if let Err(e) = spinner.spin().await {
                tracing::error!("spinner of {fqn} stopped: {e}");
            }
        });

        // Our own /clock subscriber (ros2-client's reads the wrong type, see the ros2-client notes).
        let clock_topic = Self::topic_for::<Clock>(&mut node, &names, "/clock", &qos::clock_subscription())?;
        let clock_sub: Subscription<Clock> = node
            .create_subscription(&clock_topic, Some(qos::clock_subscription()))
            .map_err(dds("/clock subscription"))?;
        let clock_feed = clock.clone();
        let clock_task = handle.spawn(async move {
            let stream = clock_sub.async_stream();
            futures::pin_mut!(stream);
            while let Some(msg) = stream.next().await {
                match msg {
                    Ok((c, _)) => clock_feed.set_sim_time(c.clock),
                    Err(e) => tracing::warn!("/clock: {e}"),
                }
            }
        });

        tracing::info!(
            "node {} up on domain {}{}{}",
            names.fully_qualified_node_name(),
            config.domain_id,
            if config.localhost_only { " (loopback only)" } else { "" },
            if use_sim_time { ", sim time" } else { "" }
        );
        let rt = NodeRuntime {
            param_task,
            clock_task,
            spinner_task,
            node,
            context,
            names,
            clock,
            shutdown: Shutdown::new(),
            config,
        };
        Ok((rt, params))
    }

    fn topic_for<M: RosMessage>(
        node: &mut Node,
        names: &NameResolver,
        topic: &str,
        qos: &QosProfile,
    ) -> Result<ros2_client::dds::rustdds::Topic, RuntimeError> {
        let abs = names.resolve(topic)?;
        let name = Name::parse(&abs).map_err(dds(format!("topic name {abs}")))?;
        node.create_topic(&name, M::type_name(), qos)
            .map_err(dds(format!("topic {abs}")))
    }

    fn ros_name(&self, name: &str) -> Result<Name, RuntimeError> {
        let abs = self.names.resolve(name)?;
        Name::parse(&abs).map_err(dds(format!("name {abs}")))
    }

    /// A publisher on `topic` (resolved: namespace, `~/`, remaps).
    pub fn publisher<M: RosMessage>(&mut self, topic: &str, qos: QosProfile) -> Result<Publisher<M>, RuntimeError> {
        let t = Self::topic_for::<M>(&mut self.node, &self.names, topic, &qos)?;
        self.node
            .create_publisher(&t, Some(qos))
            .map_err(dds(format!("publisher {topic}")))
    }

    /// A subscription on `topic` (resolved). Read with `take()`, `async_take().await` or `async_stream()`.
    pub fn subscription<M: RosMessage>(
        &mut self,
        topic: &str,
        qos: QosProfile,
    ) -> Result<Subscription<M>, RuntimeError> {
        let t = Self::topic_for::<M>(&mut self.node, &self.names, topic, &qos)?;
        self.node
            .create_subscription(&t, Some(qos))
            .map_err(dds(format!("subscription {topic}")))
    }

    /// A service server (Enhanced mapping, service QoS): read [`ServiceServer::requests`],
    /// answer with [`ServiceServer::reply`] (never waits).
    pub fn service_server<S: RosService>(&mut self, name: &str) -> Result<ServiceServer<S>, RuntimeError> {
        let abs = self.resolve(name)?;
        make_server(&mut self.node, &abs)
    }

    /// A service client (Enhanced mapping): [`ServiceClient::call`] has a timeout and resends.
    pub fn service_client<S: RosService>(&mut self, name: &str) -> Result<ServiceClient<S>, RuntimeError> {
        let n = self.ros_name(name)?;
        let client = self
            .node
            .create_client(
                ServiceMapping::Enhanced,
                &n,
                &S::type_name(),
                qos::services(),
                qos::services(),
            )
            .map_err(dds(format!("service client {name}")))?;
        Ok(ServiceClient::new(client, self.resolve(name)?))
    }

    /// An action server accepting every goal (see [`crate::action_server`]).
    pub fn action_server<A: RosAction + 'static>(&mut self, name: &str) -> Result<ActionServer<A>, RuntimeError>
    where
        A::Result: Default,
    {
        self.action_server_with::<A>(name, |_| Ok(()))
    }

    /// An action server whose `filter` accepts or rejects (with a logged reason) each goal.
    pub fn action_server_with<A: RosAction + 'static>(
        &mut self,
        name: &str,
        filter: impl Fn(&A::Goal) -> Result<(), String> + Send + 'static,
    ) -> Result<ActionServer<A>, RuntimeError>
    where
        A::Result: Default,
    {
        let n = self.ros_name(name)?;
        let inner = self
            .node
            .create_action_server(ServiceMapping::Enhanced, &n, &A::type_name(), qos::action_server())
            .map_err(dds(format!("action server {name}")))?;
        ActionServer::start(self.resolve(name)?, inner, Box::new(filter), self.clock.clone())
            .map_err(dds(format!("action server {name}")))
    }

    /// An action client (Enhanced mapping, rcl QoS); [`crate::GoalClient`] wraps it with resends and timeouts.
    pub fn action_client<A: RosAction>(&mut self, name: &str) -> Result<ActionClientOf<A>, RuntimeError> {
        let n = self.ros_name(name)?;
        self.node
            .create_action_client(ServiceMapping::Enhanced, &n, &A::type_name(), qos::action_client())
            .map_err(dds(format!("action client {name}")))
    }

    /// Resolves a name as the endpoints do (absolute, remapped).
    pub fn resolve(&self, name: &str) -> Result<String, RuntimeError> {
        Ok(self.names.resolve(name)?)
    }

    /// The node's clock (system or `/clock`).
    pub fn clock(&self) -> RosClock {
        self.clock.clone()
    }

    /// The node's shutdown signal (SIGINT/SIGTERM trigger it when started with `from_args`).
    pub fn shutdown(&self) -> Shutdown {
        self.shutdown.clone()
    }

    /// Base name.
    pub fn name(&self) -> &str {
        self.names.node_name()
    }

    /// `/ns/name`.
    pub fn fully_qualified_name(&self) -> String {
        self.names.fully_qualified_node_name()
    }

    /// The config it was started with.
    pub fn config(&self) -> &NodeConfig {
        &self.config
    }

    /// The ros2-client node (escape hatch: `wait_for_*`, graph queries, rosout logging handle).
    pub fn node(&self) -> &Node {
        &self.node
    }

    /// The ros2-client node, mutably.
    pub fn node_mut(&mut self) -> &mut Node {
        &mut self.node
    }

    /// The DDS context.
    pub fn context(&self) -> &Context {
        &self.context
    }

    /// Waits until `publisher` has a matched subscriber, at most `timeout`.
    pub async fn wait_for_subscriber<M: serde::Serialize>(
        &self,
        publisher: &Publisher<M>,
        timeout: Duration,
    ) -> Result<(), RuntimeError> {
        wait_in_slices("a subscriber to match", timeout, || {
            publisher.wait_for_subscription(&self.node)
        })
        .await
    }

    /// Waits until `subscription` has a matched publisher, at most `timeout`.
    pub async fn wait_for_publisher<M: 'static>(
        &self,
        subscription: &Subscription<M>,
        timeout: Duration,
    ) -> Result<(), RuntimeError> {
        wait_in_slices("a publisher to match", timeout, || {
            subscription.wait_for_publisher(&self.node)
        })
        .await
    }

    /// Waits until the server of `client` is matched, at most `timeout`.
    pub async fn wait_for_service<Req, Resp>(
        &self,
        client: &Client<Req, Resp>,
        timeout: Duration,
    ) -> Result<(), RuntimeError>
    where
        Req: ros2_client::Message + Clone + 'static,
        Resp: ros2_client::Message + 'static,
    {
        wait_in_slices("the service server", timeout, || client.wait_for_service(&self.node)).await
    }
}

impl Drop for NodeRuntime {
    fn drop(&mut self) {
        self.param_task.abort();
        self.clock_task.abort();
        self.node.stop_spinner();
        self.spinner_task.abort();
    }
}

/// A service server of `S` on `node` at the absolute name `abs`; every server of a node is made here.
pub(crate) fn make_server<S: RosService>(node: &mut Node, abs: &str) -> Result<ServiceServer<S>, RuntimeError> {
    let name = Name::parse(abs).map_err(dds(format!("service name {abs}")))?;
    let server = node
        .create_server(
            ServiceMapping::Enhanced,
            &name,
            &S::type_name(),
            qos::services(),
            qos::service_responses(),
        )
        .map_err(dds(format!("service server {abs}")))?;
    Ok(ServiceServer::new(server, abs.to_string()))
}

/// Runs `fut` for at most `timeout`; `what` names it in the error.
pub async fn with_timeout<T>(what: &str, timeout: Duration, fut: impl Future<Output = T>) -> Result<T, RuntimeError> {
    tokio::time::timeout(timeout, fut)
        .await
        .map_err(|_| RuntimeError::Timeout {
            what: what.to_string(),
            after: timeout,
        })
}
