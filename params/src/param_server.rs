//! Our own ROS parameter services (`~/list_parameters`, `~/get_parameters`, `~/get_parameter_types`,
//! `~/set_parameters`, `~/set_parameters_atomically`, `~/describe_parameters`) over a [`Params`]
//! store plus `use_sim_time`, and `/parameter_events`. ros2-client's built-in services are
//! turned off: they cannot describe our ranges/descriptions and keep `use_sim_time` to themselves.

use crate::clock::RosClock;
use crate::qos;
use crate::typed::{describe_value, NodeParams, ParamError, Params};
use futures::StreamExt;
use ros2_client::parameters::{raw, ParameterType};
use ros2_client::rcl_interfaces::{
    DescribeParametersRequest, DescribeParametersResponse, GetParameterTypesRequest, GetParameterTypesResponse,
    GetParametersRequest, GetParametersResponse, ListParametersRequest, ListParametersResponse, ListParametersResult,
    SetParametersAtomicallyResponse, SetParametersRequest, SetParametersResponse,
};
use ros2_client::{Message, Name, Node, ParameterValue, Publisher, Server, ServiceMapping, ServiceTypeName};

/// The built-in parameter every node has.
pub const USE_SIM_TIME: &str = "use_sim_time";

/// The six servers and the event publisher, created on the node; run with [`ParamServer::run`].
pub struct ParamServer<P: NodeParams> {
    params: Params<P>,
    clock: RosClock,
    node_fqn: String,
    list: Server<ListParametersRequest, ListParametersResponse>,
    get: Server<GetParametersRequest, GetParametersResponse>,
    types: Server<GetParameterTypesRequest, GetParameterTypesResponse>,
    set: Server<SetParametersRequest, SetParametersResponse>,
    set_atomic: Server<SetParametersRequest, SetParametersAtomicallyResponse>,
    describe: Server<DescribeParametersRequest, DescribeParametersResponse>,
    events: Publisher<raw::ParameterEvent>,
}

fn server<Req: Message + Clone + 'static, Resp: Message + 'static>(
    node: &mut Node,
    node_fqn: &str,
    srv: &str,
    ty: &str,
) -> Result<Server<Req, Resp>, String> {
    let full = format!("{node_fqn}/{srv}");
    let name = Name::parse(&full).map_err(|e| format!("{full}: {e}"))?;
    node.create_server(
        ServiceMapping::Enhanced,
        &name,
        &ServiceTypeName::new("rcl_interfaces", ty),
        qos::services(),
        qos::service_responses(),
    )
    .map_err(|e| format!("{full}: {e}"))
}

impl<P: NodeParams> ParamServer<P> {
    /// Creates the services under the node's fully qualified name.
    pub fn new(
        node: &mut Node,
        context: &ros2_client::Context,
        node_fqn: &str,
        params: Params<P>,
        clock: RosClock,
    ) -> Result<Self, String> {
        let topic = context.get_parameter_events_topic();
        let events = node
            .create_publisher(&topic, None)
            .map_err(|e| format!("/parameter_events: {e}"))?;
        Ok(ParamServer {
            list: server(node, node_fqn, "list_parameters", "ListParameters")?,
            get: server(node, node_fqn, "get_parameters", "GetParameters")?,
            types: server(node, node_fqn, "get_parameter_types", "GetParameterTypes")?,
            set: server(node, node_fqn, "set_parameters", "SetParameters")?,
            set_atomic: server(node, node_fqn, "set_parameters_atomically", "SetParametersAtomically")?,
            describe: server(node, node_fqn, "describe_parameters", "DescribeParameters")?,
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

    fn value(&self, name: &str) -> ParameterValue {
        if name == USE_SIM_TIME {
            return ParameterValue::Boolean(self.clock.is_sim());
        }
        self.params
            .values()
            .into_iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| v)
            .unwrap_or(ParameterValue::NotSet)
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

    fn set_one(&self, name: &str, value: &ParameterValue) -> Result<bool, String> {
        if name == USE_SIM_TIME {
            return match value {
                ParameterValue::Boolean(b) => {
                    let changed = self.clock.is_sim() != *b;
                    self.clock.set_use_sim_time(*b);
                    Ok(changed)
                }
                other => Err(format!(
                    "parameter `use_sim_time`: expected bool, got {}",
                    describe_value(other)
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
                    value: self.value(&n).into(),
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
            d.r#type = ParameterType::Bool as u8;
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
                ParameterType::Integer | ParameterType::IntegerArray => d.integer_range.push(raw::IntegerRange {
                    from_value: lo.ceil() as i64,
                    to_value: hi.floor() as i64,
                    step: 0,
                }),
                ParameterType::Double | ParameterType::DoubleArray => {
                    d.floating_point_range.push(raw::FloatingPointRange {
                        from_value: lo,
                        to_value: hi,
                        step: 0.0,
                    })
                }
                _ => {}
            }
            if matches!(
                spec.param_type,
                ParameterType::IntegerArray | ParameterType::DoubleArray
            ) {
                d.additional_constraints = format!("every element in {}", spec.range_text());
            }
        }
        d
    }

    /// Serves requests until the task is dropped/aborted.
    pub async fn run(self) {
        let mut list = self.list.receive_request_stream();
        let mut get = self.get.receive_request_stream();
        let mut types = self.types.receive_request_stream();
        let mut set = self.set.receive_request_stream();
        let mut set_atomic = self.set_atomic.receive_request_stream();
        let mut describe = self.describe.receive_request_stream();
        let fqn = &self.node_fqn;
        loop {
            futures::select! {
                r = list.select_next_some() => if let Ok((id, req)) = r {
                    let resp = ListParametersResponse { result: self.list(&req) };
                    if self.list.async_send_response(id, resp).await.is_err() { tracing::warn!("{fqn}: list_parameters reply failed"); }
                },
                r = get.select_next_some() => if let Ok((id, req)) = r {
                    let values = req.names.iter().map(|n| self.value(n).into()).collect();
                    if self.get.async_send_response(id, GetParametersResponse { values }).await.is_err() { tracing::warn!("{fqn}: get_parameters reply failed"); }
                },
                r = types.select_next_some() => if let Ok((id, req)) = r {
                    let values = req.names.iter().map(|n| self.value(n).to_parameter_type() as u8).collect();
                    if self.types.async_send_response(id, GetParameterTypesResponse { values }).await.is_err() { tracing::warn!("{fqn}: get_parameter_types reply failed"); }
                },
                r = set.select_next_some() => if let Ok((id, req)) = r {
                    let mut changed = Vec::new();
                    let results = req.parameter.into_iter().map(|p| {
                        let value = ParameterValue::from(p.value);
                        match self.set_one(&p.name, &value) {
                            Ok(c) => { if c { changed.push(p.name.clone()); } tracing::info!("{fqn}: parameter {} set to {}", p.name, describe_value(&value)); raw::SetParametersResult { successful: true, reason: String::new() } }
                            Err(reason) => { tracing::warn!("{fqn}: refused set: {reason}"); raw::SetParametersResult { successful: false, reason } }
                        }
                    }).collect();
                    self.publish_changes(changed);
                    if self.set.async_send_response(id, SetParametersResponse { results }).await.is_err() { tracing::warn!("{fqn}: set_parameters reply failed"); }
                },
                r = set_atomic.select_next_some() => if let Ok((id, req)) = r {
                    let items: Vec<(String, ParameterValue)> = req.parameter.into_iter().map(|p| (p.name, ParameterValue::from(p.value))).collect();
                    let result = match self.set_atomically(&items) {
                        Ok(changed) => { self.publish_changes(changed); raw::SetParametersResult { successful: true, reason: String::new() } }
                        Err(reason) => raw::SetParametersResult { successful: false, reason },
                    };
                    if self.set_atomic.async_send_response(id, SetParametersAtomicallyResponse { result }).await.is_err() { tracing::warn!("{fqn}: set_parameters_atomically reply failed"); }
                },
                r = describe.select_next_some() => if let Ok((id, req)) = r {
                    let values = req.names.iter().map(|n| self.describe_one(n)).collect();
                    if self.describe.async_send_response(id, DescribeParametersResponse { values }).await.is_err() { tracing::warn!("{fqn}: describe_parameters reply failed"); }
                },
            }
        }
    }

    fn set_atomically(&self, items: &[(String, ParameterValue)]) -> Result<Vec<String>, String> {
        let mut sim = None;
        let mut typed = Vec::new();
        for (n, v) in items {
            if n == USE_SIM_TIME {
                match v {
                    ParameterValue::Boolean(b) => sim = Some(*b),
                    other => {
                        return Err(format!(
                            "parameter `use_sim_time`: expected bool, got {}",
                            describe_value(other)
                        ))
                    }
                }
            } else {
                typed.push((n.clone(), v.clone()));
            }
        }
        let before: Vec<ParameterValue> = items.iter().map(|(n, _)| self.value(n)).collect();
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
