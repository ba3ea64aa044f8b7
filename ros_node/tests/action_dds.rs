//! `ros_node`'s action server and client, and its services, over DDS on loopback (domains
//! 20..24): goals with feedback and results (asked for any number of times, before or after the
//! end), rejection by the filter, cancel (answered before the end; ended and unknown goals get
//! rcl's codes), a goal whose client never asks for its result holding nothing up, a dropped
//! handle ending its goal, and service calls that time out without poisoning the client.

#![allow(clippy::unwrap_used, reason = "test helpers: a failed unwrap is a failed test")]

use std::time::Duration;

use futures::StreamExt;
use interfaces::geometry_msgs::PoseStamped;
use interfaces::nav2_msgs::{ClearEntireCostmap, ClearEntireCostmapRequest, ClearEntireCostmapResponse};
use interfaces::omninav_msgs::{ReachPose, ReachPoseFeedback, ReachPoseGoal, ReachPoseResult};
use interfaces::{GoalId, GoalStatusEnum};
use params::NoParams;
use ros_node::CancelGoalResponseEnum;
use ros_node::{
    ActionError, ActionServer, GoalClient, GoalEnd, GoalHandle, NodeConfig, NodeRuntime, RuntimeError, ServerEvent,
};

const T: Duration = Duration::from_secs(10);

fn goal(x: f64) -> ReachPoseGoal {
    ReachPoseGoal {
        pose: PoseStamped::from_xy_yaw("odom", Default::default(), x, 0.0, 0.0),
        ..Default::default()
    }
}

fn result_for(g: &ReachPoseGoal, code: u16) -> ReachPoseResult {
    ReachPoseResult {
        error_code: code,
        error_msg: format!("code {code}"),
        final_pose: g.pose.clone(),
    }
}

/// A server node and a client node on `domain`, the client's services matched.
async fn pair(
    domain: u16,
    filter: impl Fn(&ReachPoseGoal) -> Result<(), String> + Send + 'static,
) -> (NodeRuntime, ActionServer<ReachPose>, NodeRuntime, GoalClient<ReachPose>) {
    let (mut srv_rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("server", domain)).unwrap();
    let server = srv_rt.action_server_with::<ReachPose>("reach_pose", filter).unwrap();
    let (mut cli_rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("client", domain)).unwrap();
    let client = GoalClient::<ReachPose>::new(&mut cli_rt, "reach_pose").unwrap();
    client.wait_for_server(&cli_rt, T).await.unwrap();
    (srv_rt, server, cli_rt, client)
}

async fn next_goal(server: &mut ActionServer<ReachPose>) -> (GoalHandle<ReachPose>, ReachPoseGoal) {
    match tokio::time::timeout(T, server.next()).await {
        Ok(Some(ServerEvent::Goal(h, g))) => (h, g),
        Ok(Some(ServerEvent::Cancel(id))) => panic!("a cancel of {id:?} instead of a goal"),
        Ok(None) => panic!("the server stopped"),
        Err(_) => panic!("no goal within {T:?}"),
    }
}

async fn next_cancel(server: &mut ActionServer<ReachPose>) -> GoalId {
    match tokio::time::timeout(T, server.next()).await {
        Ok(Some(ServerEvent::Cancel(id))) => id,
        Ok(Some(ServerEvent::Goal(h, _))) => panic!("a goal {:?} instead of a cancel", h.id()),
        Ok(None) => panic!("the server stopped"),
        Err(_) => panic!("no cancel within {T:?}"),
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn results_are_answered_before_and_after_the_end_any_number_of_times() {
    let (_s, mut server, _c, client) = pair(20, |_| Ok(())).await;
    let g = goal(1.0);
    let id = client.send_goal(g.clone(), T).await.unwrap();
    let (handle, got) = next_goal(&mut server).await;
    assert_eq!((handle.id(), got.pose.pose.position.x), (id, 1.0));

    // Asked before the end: answered when it ends; feedback meanwhile.
    let waiting = async {
        let mut feedback = Vec::new();
        let r = client
            .result(id, Some(T), |f: ReachPoseFeedback| feedback.push(f.distance_remaining))
            .await;
        (r, feedback)
    };
    let finish = async {
        for d in [3.0, 2.0, 1.0] {
            handle.feedback(ReachPoseFeedback {
                distance_remaining: d,
                ..Default::default()
            });
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
        handle.finish(GoalEnd::Succeeded, result_for(&g, 0));
    };
    let ((r, feedback), ()) = tokio::join!(waiting, finish);
    let (status, result) = r.unwrap();
    assert_eq!(status, GoalStatusEnum::Succeeded);
    assert_eq!(result, result_for(&g, 0));
    assert!(
        !feedback.is_empty() && feedback.iter().all(|d| [3.0, 2.0, 1.0].contains(d)),
        "{feedback:?}"
    );

    // Asked again after the end: the same answer, twice.
    for _ in 0..2 {
        let (status, again) = client.result(id, Some(T), |_| {}).await.unwrap();
        assert_eq!((status, again), (GoalStatusEnum::Succeeded, result_for(&g, 0)));
    }
    // A goal the server never had: UNKNOWN, as rcl_action answers.
    let (status, _) = client.result(GoalId::new_random(), Some(T), |_| {}).await.unwrap();
    assert_eq!(status, GoalStatusEnum::Unknown);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_filter_rejects_with_a_reason_and_accepted_goals_go_on() {
    let (_s, mut server, _c, client) = pair(21, |g| {
        if g.pose.pose.position.x.is_finite() {
            Ok(())
        } else {
            Err("the goal pose is not finite".into())
        }
    })
    .await;
    let e = client.send_goal(goal(f64::NAN), T).await.unwrap_err();
    assert!(matches!(e, ActionError::Rejected { .. }), "{e}");
    let id = client.send_goal(goal(2.0), T).await.unwrap();
    let (handle, g) = next_goal(&mut server).await;
    assert_eq!(handle.id(), id, "the rejected goal never reached the node");
    handle.finish(GoalEnd::Aborted, result_for(&g, 9201));
    let (status, r) = client.result(id, Some(T), |_| {}).await.unwrap();
    assert_eq!((status, r.error_code), (GoalStatusEnum::Aborted, 9201));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn cancel_is_answered_first_and_ended_or_unknown_goals_are_refused_with_rcls_codes() {
    let (_s, mut server, _c, client) = pair(22, |_| Ok(())).await;
    let g = goal(1.0);
    let id = client.send_goal(g.clone(), T).await.unwrap();
    let (handle, _) = next_goal(&mut server).await;
    let cancel = client.cancel(id, T).await.unwrap();
    assert_eq!(cancel.return_code, CancelGoalResponseEnum::None);
    assert_eq!(
        cancel.goals_canceling.iter().map(|i| i.goal_id).collect::<Vec<_>>(),
        [id]
    );
    assert_eq!(next_cancel(&mut server).await, id);
    handle.finish(GoalEnd::Canceled, result_for(&g, 0));
    let (status, _) = client.result(id, Some(T), |_| {}).await.unwrap();
    assert_eq!(status, GoalStatusEnum::Canceled);
    assert_eq!(
        client.cancel(id, T).await.unwrap().return_code,
        CancelGoalResponseEnum::GoalTerminated
    );
    assert_eq!(
        client.cancel(GoalId::new_random(), T).await.unwrap().return_code,
        CancelGoalResponseEnum::UnknownGoal
    );
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_result_nobody_asks_for_holds_up_nothing_and_a_dropped_handle_aborts() {
    let (_s, mut server, _c, client) = pair(23, |_| Ok(())).await;
    // Goal 1 ends; its client never asks for the result.
    let first = client.send_goal(goal(1.0), T).await.unwrap();
    let (h1, g1) = next_goal(&mut server).await;
    h1.finish(GoalEnd::Succeeded, result_for(&g1, 0));
    // Goal 2 is served at once regardless.
    let second = client.send_goal(goal(2.0), T).await.unwrap();
    let (h2, g2) = next_goal(&mut server).await;
    h2.finish(GoalEnd::Succeeded, result_for(&g2, 0));
    let (status, r) = client.result(second, Some(T), |_| {}).await.unwrap();
    assert_eq!((status, r.final_pose.pose.position.x), (GoalStatusEnum::Succeeded, 2.0));
    // The status topic shows goal 1 ended (the latest status array lists every kept goal).
    let deadline = std::time::Instant::now() + T;
    loop {
        let statuses = tokio::time::timeout(T, client.raw().async_receive_status())
            .await
            .unwrap()
            .unwrap();
        let one = statuses.status_list.iter().find(|s| s.goal_info.goal_id == first);
        if one.map(|s| s.status) == Some(GoalStatusEnum::Succeeded) {
            break;
        }
        assert!(
            std::time::Instant::now() < deadline,
            "goal 1 not SUCCEEDED on the status topic: {one:?}"
        );
    }
    // Goal 3's handle is dropped by the node: it ends ABORTED.
    let third = client.send_goal(goal(3.0), T).await.unwrap();
    drop(next_goal(&mut server).await);
    let (status, _) = client.result(third, Some(T), |_| {}).await.unwrap();
    assert_eq!(status, GoalStatusEnum::Aborted);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_service_call_times_out_without_a_server_and_the_next_one_is_answered() {
    let (mut cli_rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("client", 24)).unwrap();
    let client = cli_rt.service_client::<ClearEntireCostmap>("/layer/clear").unwrap();
    let e = client
        .call(ClearEntireCostmapRequest::default(), Duration::from_millis(500))
        .await
        .unwrap_err();
    assert!(matches!(e, RuntimeError::Timeout { .. }), "{e}");

    let (mut srv_rt, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("layer", 24)).unwrap();
    let server = srv_rt.service_server::<ClearEntireCostmap>("~/clear").unwrap();
    let serve = tokio::spawn(async move {
        let mut requests = std::pin::pin!(server.requests());
        while let Some((id, _)) = requests.next().await {
            server.reply(id, ClearEntireCostmapResponse::default());
        }
    });
    // The first is sent before discovery completes: resent until answered.
    for _ in 0..20 {
        client.call(ClearEntireCostmapRequest::default(), T).await.unwrap();
    }
    serve.abort();
}
