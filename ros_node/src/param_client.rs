//! A client for another node's ROS parameter services (list/get/set/describe), with timeouts and
//! resends: what `ros2 param` does, for tests and tools.

use crate::param_server::{DescribeParameters, GetParameters, ListParameters, SetParameters};
use crate::param_value::{from_wire, to_wire};
use crate::runtime::{NodeRuntime, RuntimeError};
use crate::service::ServiceClient;
use params::ParamValue;
use ros2_client::parameters::raw;
use ros2_client::rcl_interfaces::{
    DescribeParametersRequest, GetParametersRequest, ListParametersRequest, SetParametersRequest,
};
use std::time::Duration;

/// Parameter services of one remote node, seen from `rt`.
pub struct ParamClient {
    list: ServiceClient<ListParameters>,
    get: ServiceClient<GetParameters>,
    set: ServiceClient<SetParameters>,
    describe: ServiceClient<DescribeParameters>,
    timeout: Duration,
}

impl std::fmt::Debug for ParamClient {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ParamClient").field("get", &self.get.name()).finish()
    }
}

impl ParamClient {
    /// Clients for `node` (e.g. `/nmpc_controller`, resolved like any name); every call waits at most `timeout`.
    pub fn new(rt: &mut NodeRuntime, node: &str, timeout: Duration) -> Result<Self, RuntimeError> {
        let base = rt.resolve(node)?;
        Ok(ParamClient {
            list: rt.service_client(&format!("{base}/list_parameters"))?,
            get: rt.service_client(&format!("{base}/get_parameters"))?,
            set: rt.service_client(&format!("{base}/set_parameters"))?,
            describe: rt.service_client(&format!("{base}/describe_parameters"))?,
            timeout,
        })
    }

    /// Waits until the remote services are matched.
    pub async fn wait(&self, rt: &NodeRuntime) -> Result<(), RuntimeError> {
        rt.wait_for_service(self.list.raw(), self.timeout).await?;
        rt.wait_for_service(self.get.raw(), self.timeout).await?;
        rt.wait_for_service(self.set.raw(), self.timeout).await?;
        rt.wait_for_service(self.describe.raw(), self.timeout).await
    }

    /// All parameter names.
    pub async fn list(&self) -> Result<Vec<String>, RuntimeError> {
        let req = ListParametersRequest {
            prefixes: vec![],
            depth: 0,
        };
        Ok(self.list.call(req, self.timeout).await?.result.names)
    }

    /// Values (`NotSet` for unknown names).
    pub async fn get(&self, names: &[&str]) -> Result<Vec<ParamValue>, RuntimeError> {
        let req = GetParametersRequest {
            names: names.iter().map(|s| s.to_string()).collect(),
        };
        let r = self.get.call(req, self.timeout).await?;
        Ok(r.values.into_iter().map(from_wire).collect())
    }

    /// Sets one parameter: `Ok(Ok(()))` accepted, `Ok(Err(reason))` refused by the node.
    pub async fn set(&self, name: &str, value: ParamValue) -> Result<Result<(), String>, RuntimeError> {
        let req = SetParametersRequest {
            parameter: vec![raw::Parameter {
                name: name.to_string(),
                value: to_wire(&value),
            }],
        };
        let r = self.set.call(req, self.timeout).await?;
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
        Ok(self.describe.call(req, self.timeout).await?.values)
    }
}
