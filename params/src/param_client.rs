//! A client for another node's ROS parameter services (list/get/set/describe), with timeouts:
//! what `ros2 param` does, for tests and tools.

use crate::qos;
use crate::runtime::{call_service, NodeRuntime, RuntimeError};
use ros2_client::parameters::raw;
use ros2_client::rcl_interfaces::{
    DescribeParametersRequest, DescribeParametersResponse, GetParametersRequest, GetParametersResponse,
    ListParametersRequest, ListParametersResponse, SetParametersRequest, SetParametersResponse,
};
use ros2_client::{Client, Message, Name, ParameterValue, ServiceMapping, ServiceTypeName};
use std::time::Duration;

/// Parameter services of one remote node, seen from `rt`.
pub struct ParamClient {
    list: Client<ListParametersRequest, ListParametersResponse>,
    get: Client<GetParametersRequest, GetParametersResponse>,
    set: Client<SetParametersRequest, SetParametersResponse>,
    describe: Client<DescribeParametersRequest, DescribeParametersResponse>,
    timeout: Duration,
}

fn client<Req: Message + Clone + 'static, Resp: Message + 'static>(
    rt: &mut NodeRuntime,
    node: &str,
    srv: &str,
    ty: &str,
) -> Result<Client<Req, Resp>, RuntimeError> {
    let full = format!("{}/{srv}", rt.resolve(node)?);
    let name = Name::parse(&full).map_err(|e| RuntimeError::Dds {
        what: full.clone(),
        reason: e.to_string(),
    })?;
    rt.node_mut()
        .create_client(
            ServiceMapping::Enhanced,
            &name,
            &ServiceTypeName::new("rcl_interfaces", ty),
            qos::services(),
            qos::services(),
        )
        .map_err(|e| RuntimeError::Dds {
            what: full,
            reason: e.to_string(),
        })
}

impl ParamClient {
    /// Clients for `node` (e.g. `/nmpc_controller`, resolved like any name); every call waits at most `timeout`.
    pub fn new(rt: &mut NodeRuntime, node: &str, timeout: Duration) -> Result<Self, RuntimeError> {
        Ok(ParamClient {
            list: client(rt, node, "list_parameters", "ListParameters")?,
            get: client(rt, node, "get_parameters", "GetParameters")?,
            set: client(rt, node, "set_parameters", "SetParameters")?,
            describe: client(rt, node, "describe_parameters", "DescribeParameters")?,
            timeout,
        })
    }

    /// Waits until the remote services are matched.
    pub async fn wait(&self, rt: &NodeRuntime) -> Result<(), RuntimeError> {
        rt.wait_for_service(&self.list, self.timeout).await?;
        rt.wait_for_service(&self.get, self.timeout).await?;
        rt.wait_for_service(&self.set, self.timeout).await?;
        rt.wait_for_service(&self.describe, self.timeout).await
    }

    /// All parameter names.
    pub async fn list(&self) -> Result<Vec<String>, RuntimeError> {
        let r = call_service(
            &self.list,
            ListParametersRequest {
                prefixes: vec![],
                depth: 0,
            },
            self.timeout,
        )
        .await?;
        Ok(r.result.names)
    }

    /// Values (`NotSet` for unknown names).
    pub async fn get(&self, names: &[&str]) -> Result<Vec<ParameterValue>, RuntimeError> {
        let req = GetParametersRequest {
            names: names.iter().map(|s| s.to_string()).collect(),
        };
        let r = call_service(&self.get, req, self.timeout).await?;
        Ok(r.values.into_iter().map(ParameterValue::from).collect())
    }

    /// Sets one parameter: `Ok(Ok(()))` accepted, `Ok(Err(reason))` refused by the node.
    pub async fn set(&self, name: &str, value: ParameterValue) -> Result<Result<(), String>, RuntimeError> {
        let req = SetParametersRequest {
            parameter: vec![raw::Parameter {
                name: name.to_string(),
                value: value.into(),
            }],
        };
        let r = call_service(&self.set, req, self.timeout).await?;
        match r.results.into_iter().next() {
            Some(x) if x.successful => Ok(Ok(())),
            Some(x) => Ok(Err(x.reason)),
            None => Err(RuntimeError::Call {
                what: "set_parameters".into(),
                reason: "empty response".into(),
            }),
        }
    }

    /// Descriptors (type, description, ranges, read-only).
    pub async fn describe(&self, names: &[&str]) -> Result<Vec<raw::ParameterDescriptor>, RuntimeError> {
        let req = DescribeParametersRequest {
            names: names.iter().map(|s| s.to_string()).collect(),
        };
        Ok(call_service(&self.describe, req, self.timeout).await?.values)
    }
}
