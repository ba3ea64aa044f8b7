//! Our own ROS parameter services (`~/list_parameters`, `~/get_parameters`, `~/get_parameter_types`,
//! `~/set_parameters`, `~/set_parameters_atomically`, `~/describe_parameters`) over a [`Params`]
//! store plus `use_sim_time`, and `/parameter_events`. ros2-client's built-in services are
//! turned off: they cannot describe our ranges/descriptions and keep `use_sim_time` to themselves.

use crate::clock::RosClock;
use crate::param_value::{from_wire, to_wire};
use crate::runtime::{make_server, RuntimeError};
use crate::service::ServiceServer;
use futures::StreamExt;
use interfaces::RosService;
use params::{NodeParams, ParamError, ParamType, ParamValue, Params};
use ros2_client::parameters::raw;
use ros2_client::rcl_interfaces::{
    DescribeParametersRequest, DescribeParametersResponse, GetParameterTypesRequest, GetParameterTypesResponse,
    GetParametersRequest, GetParametersResponse, ListParametersRequest, ListParametersResponse, ListParametersResult,
    SetParametersAtomicallyResponse, SetParametersRequest, SetParametersResponse,
};
use ros2_client::{Node, Publisher};

/// The built-in parameter every node has.
pub const USE_SIM_TIME: &str = "use_sim_time";

macro_rules! rcl_service {
    ($(#[$doc:meta])* $name:ident, $req:ty, $resp:ty) => {
        $(#[$doc])*
        #[derive(Debug)]
        pub struct $name;
        impl RosService for $name {
            type Request = $req;
            type Response = $resp;
            const PACKAGE: &'static str = "rcl_interfaces";
            const NAME: &'static str = stringify!($name);
        }
    };
}

rcl_service!(
    /// `rcl_interfaces/srv/ListParameters`.
    ListParameters, ListParametersRequest, ListParametersResponse
);
rcl_service!(
    /// `rcl_interfaces/srv/GetParameters`.
    GetParameters, GetParametersRequest, GetParametersResponse
);
rcl_service!(
    /// `rcl_interfaces/srv/GetParameterTypes`.
    GetParameterTypes, GetParameterTypesRequest, GetParameterTypesResponse
);
rcl_service!(
    /// `rcl_interfaces/srv/SetParameters`.
    SetParameters, SetParametersRequest, SetParametersResponse
);
rcl_service!(
    /// `rcl_interfaces/srv/SetParametersAtomically`.
    SetParametersAtomically, SetParametersRequest, SetParametersAtomicallyResponse
);
rcl_service!(
    /// `rcl_interfaces/srv/DescribeParameters`.
    DescribeParameters, DescribeParametersRequest, DescribeParametersResponse
);

/// The six servers and the event publisher, created on the node; run with [`ParamServer::run`].
pub(crate) struct ParamServer<P: NodeParams> {
    params: Params<P>,
    clock: RosClock,
    node_fqn: String,
    list: ServiceServer<ListParameters>,
    get: ServiceServer<GetParameters>,
    types: ServiceServer<GetParameterTypes>,
    set: ServiceServer<SetParameters>,
    set_atomic: ServiceServer<SetParametersAtomically>,
    describe: ServiceServer<DescribeParameters>,
    events: Publisher<raw::ParameterEvent>,
}

impl<P: NodeParams> ParamServer<P> {
    /// Creates the services under the node's fully qualified name.
    pub(crate) fn new(
        node: &mut Node,
        context: &ros2_client::Context,
        node_fqn: &str,
        params: Params<P>,
        clock: RosClock,
    ) -> Result<Self, RuntimeError> {
        let topic = context.get_parameter_events_topic();
        let events = node.create_publisher(&topic, None).map_err(|e| RuntimeError::Dds {
            what: "/parameter_events".into(),
            reason: e.to_string(),
        })?;
        let name = |srv: &str| format!("{node_fqn}/{srv}");
        Ok(ParamServer {
            list: make_server(node, &name("list_parameters"))?,
            get: make_server(node, &name("get_parameters"))?,
            types: make_server(node, &name("get_parameter_types"))?,
            set: make_server(node, &name("set_parameters"))?,
            set_atomic: make_server(node, &name("set_parameters_atomically"))?,
            describe: make_server(node, &name("describe_parameters"))?,
            events,
            params,
            clock,
            node_fqn: node_fqn.to_string(),
        })
    }

    fn names(&self) -> Vec<String> {
        let mut v: Vec<String> = self.params.names().into_iter().map(str::to_string).collect();
        v.push(USE_SIM_TIME.to_string());
        v
    }

    fn value(&self, name: &str) -> ParamValue {
        if name == USE_SIM_TIME {
            return ParamValue::Boolean(self.clock.is_sim());
        }
        self.params
            .values()
            .into_iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v)
            .unwrap_or(ParamValue::NotSet)
    }

    /// rclcpp's list semantics: no prefixes -> names with fewer than `depth` dots (0 = all);
    /// else names equal to a prefix or under `prefix.` within `depth` more levels.
    fn list(&self, req: &ListParametersRequest) -> ListParametersResult {
        let depth = req.depth;
        let within = |rest: &str| depth == 0 || (rest.matches('.').count() as u64) < depth;
        let mut out = ListParametersResult {
            names: vec![],
            prefixes: vec![],
        };
        for name in self.names() {
            let all = req.prefixes.is_empty() && within(&name);
            let by_prefix = req.prefixes.iter().any(|p| {
                name == *p
                    || name
                        .strip_prefix(p.as_str())
                        .and_then(|r| r.strip_prefix('.'))
                        .is_some_and(|r| within(&format!(".{r}")))
            });
            if all || by_prefix {
                if let Some((ns, _)) = name.rsplit_once('.') {
                    if !out.prefixes.iter().any(|p| p == ns) {
                        out.prefixes.push(ns.to_string());
                    }
                }
                out.names.push(name);
            }
        }
        out
    }

    fn set_one(&self, name: &str, value: &ParamValue) -> Result<bool, String> {
        if name == USE_SIM_TIME {
            return match value {
                ParamValue::Boolean(b) => {
                    let changed = self.clock.is_sim() != *b;
                    self.clock.set_use_sim_time(*b);
                    Ok(changed)
                }
                other => Err(format!(
                    "parameter `use_sim_time`: expected bool, got {}",
                    other.describe()
                )),
            };
        }
        let before = self.value(name);
        self.params.set(name, value).map_err(|e| e.to_string())?;
        Ok(before != self.value(name))
    }

    fn publish_changes(&self, changed: Vec<String>) {
        if changed.is_empty() {
            return;
        }
        let event = raw::ParameterEvent {
            stamp: ros2_client::builtin_interfaces::Time::from_nanos(self.clock.now_nanos()),
            node: self.node_fqn.clone(),
            new_parameters: vec![],
            changed_parameters: changed
                .into_iter()
                .map(|n| raw::Parameter {
                    value: to_wire(&self.value(&n)),
                    name: n,
                })
                .collect(),
            deleted_parameters: vec![],
        };
        if self.events.publish(event).is_err() {
            tracing::warn!("{}: could not publish a parameter event", self.node_fqn);
        }
    }

    fn describe_one(&self, name: &str) -> raw::ParameterDescriptor {
        let mut d = raw::ParameterDescriptor {
            name: name.to_string(),
            r#type: 0,
            description: String::new(),
            additional_constraints: String::new(),
            read_only: false,
            dynamic_typing: false,
            floating_point_range: vec![],
            integer_range: vec![],
        };
        if name == USE_SIM_TIME {
            d.r#type = ParamType::Bool as u8;
            d.description = "follow /clock (rosgraph_msgs/Clock) instead of the system clock".into();
            return d;
        }
        let Some(spec) = self.params.specs().iter().find(|s| s.name == name) else {
            d.description = "unknown parameter".into();
            return d;
        };
        d.r#type = spec.param_type as u8;
        d.description = spec.description.to_string();
        d.read_only = spec.read_only;
        if let Some((lo, hi)) = spec.range {
            match spec.param_type {
                ParamType::Integer | ParamType::IntegerArray => d.integer_range.push(raw::IntegerRange {
                    from_value: lo.ceil() as i64,
                    to_value: hi.floor() as i64,
                    step: 0,
                }),
                ParamType::Double | ParamType::DoubleArray => d.floating_point_range.push(raw::FloatingPointRange {
                    from_value: lo,
                    to_value: hi,
                    step: 0.0,
                }),
                _ => {}
            }
            if matches!(spec.param_type, ParamType::IntegerArray | ParamType::DoubleArray) {
                d.additional_constraints = format!("every element in {}", spec.range_text());
            }
        }
        d
    }

    /// Serves requests until the task is dropped/aborted. Every reply returns at once, so one
    /// request whose reply cannot go out never holds up the next.
    pub(crate) async fn run(self) {
        let mut list = std::pin::pin!(self.list.requests());
        let mut get = std::pin::pin!(self.get.requests());
        let mut types = std::pin::pin!(self.types.requests());
        let mut set = std::pin::pin!(self.set.requests());
        let mut set_atomic = std::pin::pin!(self.set_atomic.requests());
        let mut describe = std::pin::pin!(self.describe.requests());
        let fqn = &self.node_fqn;
        loop {
            tokio::select! {
                Some((id, req)) = list.next() => {
                    self.list.reply(id, ListParametersResponse { result: self.list(&req) });
                }
                Some((id, req)) = get.next() => {
                    let values = req.names.iter().map(|n| to_wire(&self.value(n))).collect();
                    self.get.reply(id, GetParametersResponse { values });
                }
                Some((id, req)) = types.next() => {
                    let values = req.names.iter().map(|n| self.value(n).param_type() as u8).collect();
                    self.types.reply(id, GetParameterTypesResponse { values });
                }
                Some((id, req)) = set.next() => {
                    let mut changed = Vec::new();
                    let results = req
                        .parameter
                        .into_iter()
                        .map(|p| {
                            let value = from_wire(p.value);
                            match self.set_one(&p.name, &value) {
                                Ok(c) => {
                                    if c {
                                        changed.push(p.name.clone());
                                    }
                                    tracing::info!("{fqn}: parameter {} set to {}", p.name, value.describe());
                                    raw::SetParametersResult { successful: true, reason: String::new() }
                                }
                                Err(reason) => {
                                    tracing::warn!("{fqn}: refused set: {reason}");
                                    raw::SetParametersResult { successful: false, reason }
                                }
                            }
                        })
                        .collect();
                    self.publish_changes(changed);
                    self.set.reply(id, SetParametersResponse { results });
                }
                Some((id, req)) = set_atomic.next() => {
                    let items: Vec<(String, ParamValue)> =
                        req.parameter.into_iter().map(|p| (p.name, from_wire(p.value))).collect();
                    let result = match self.set_atomically(&items) {
                        Ok(changed) => {
                            self.publish_changes(changed);
                            raw::SetParametersResult { successful: true, reason: String::new() }
                        }
                        Err(reason) => raw::SetParametersResult { successful: false, reason },
                    };
                    self.set_atomic.reply(id, SetParametersAtomicallyResponse { result });
                }
                Some((id, req)) = describe.next() => {
                    let values = req.names.iter().map(|n| self.describe_one(n)).collect();
                    self.describe.reply(id, DescribeParametersResponse { values });
                }
                else => return,
            }
        }
    }

    fn set_atomically(&self, items: &[(String, ParamValue)]) -> Result<Vec<String>, String> {
        let mut sim = None;
        let mut typed = Vec::new();
        for (n, v) in items {
            if n == USE_SIM_TIME {
                match v {
                    ParamValue::Boolean(b) => sim = Some(*b),
                    other => {
                        return Err(format!(
                            "parameter `use_sim_time`: expected bool, got {}",
                            other.describe()
                        ))
                    }
                }
            } else {
                typed.push((n.clone(), v.clone()));
            }
        }
        let before: Vec<ParamValue> = items.iter().map(|(n, _)| self.value(n)).collect();
        self.params.set_many(&typed).map_err(|e: ParamError| e.to_string())?;
        if let Some(b) = sim {
            self.clock.set_use_sim_time(b);
        }
        Ok(items
            .iter()
            .zip(before)
            .filter(|((n, _), b)| self.value(n) != *b)
            .map(|((n, _), _)| n.clone())
            .collect())
    }
}
