//! Bench binary: latency from a cmd_vel sample to the wheel command on the wire, through the
//! base_controller node over DDS on loopback (one process, own Contexts, domain 35), against a
//! baseline of one plain DDS hop (Twist probe -> probe) measured the same way; prints p50/p99
//! and the ratio of ours to two baseline hops (cmd_vel -> controller -> wheel_commands is two).
//!
//! `cargo bench -p mecanum_base --bench cmd_latency`

use futures::StreamExt;
use interfaces::geometry_msgs::Twist;
use interfaces::sensor_msgs::JointState;
use mecanum_base::node::{BaseController, BaseControllerParams};
use params::NoParams;
use ros_node::{qos, NodeConfig, NodeRuntime};
use std::time::{Duration, Instant};

const D: u16 = 35;
const N: usize = 400;

fn pct(v: &mut [f64], p: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * p).round() as usize]
}

async fn measure<M: 'static, S>(
    mut send: impl FnMut(f64) -> futures::future::BoxFuture<'static, ()>,
    stream: &mut S,
    matches: impl Fn(&M, f64) -> bool,
) -> Vec<f64>
where
    S: futures::Stream<Item = Result<(M, ros_node::MessageInfo), ros_node::ReadError>> + Unpin,
{
    let mut out = Vec::with_capacity(N);
    let mut lost = 0;
    for i in 0..N + 20 {
        let vx = 0.001 * (i % 100 + 1) as f64;
        let t0 = Instant::now();
        send(vx).await;
        let got = tokio::time::timeout(Duration::from_millis(500), async {
            loop {
                if let Some(Ok((m, _))) = stream.next().await {
                    if matches(&m, vx) {
                        return;
                    }
                }
            }
        })
        .await;
        match got {
            Ok(()) if i >= 20 => out.push(t0.elapsed().as_secs_f64() * 1e3),
            Ok(()) => {}
            Err(_) => lost += 1,
        }
        tokio::time::sleep(Duration::from_millis(5)).await;
    }
    if lost > 0 {
        println!("  ({lost} samples timed out)");
    }
    out
}

#[tokio::main(flavor = "multi_thread", worker_threads = 2)]
async fn main() {
    // ours: probe -> cmd_vel -> base_controller -> wheel_commands -> probe
    let (rt, p) = NodeRuntime::new::<BaseControllerParams>(NodeConfig::new("base_controller", D)).expect("node");
    let node = ros_node::spawn_on::<BaseController>(rt, p).expect("node");
    let (mut probe, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("probe", D)).expect("probe");
    let cmd = std::sync::Arc::new(probe.publisher::<Twist>("cmd_vel", qos::reliable(10)).expect("pub"));
    let wheels = probe
        .subscription::<JointState>("wheel_commands", qos::reliable(10))
        .expect("sub");
    probe
        .wait_for_subscriber(&cmd, Duration::from_secs(10))
        .await
        .expect("controller matched");
    probe
        .wait_for_publisher(&wheels, Duration::from_secs(10))
        .await
        .expect("wheels matched");
    let g = BaseControllerParams::default().settings().geometry;
    let mut ws = Box::pin(wheels.async_stream());
    let c = cmd.clone();
    let mut ours = measure(
        move |vx| {
            let c = c.clone();
            Box::pin(async move {
                let _ = c.async_publish(Twist::planar(vx, 0.0, 0.0)).await;
            })
        },
        &mut ws,
        |m: &JointState, vx| {
            let want = g.inverse(mecanum_base::BodyTwist {
                vx_m_s: vx,
                vy_m_s: 0.0,
                wz_rad_s: 0.0,
            });
            m.velocity.len() == 4 && (m.velocity[0] - want[0]).abs() < 1e-12
        },
    )
    .await;
    let _ = node.stop(Duration::from_secs(5)).await;

    // baseline: one plain DDS hop probe -> listener
    let (mut listener, _) = NodeRuntime::new::<NoParams>(NodeConfig::new("listener", D)).expect("listener");
    let hop_pub = std::sync::Arc::new(probe.publisher::<Twist>("hop", qos::reliable(10)).expect("pub"));
    let hop_sub = listener.subscription::<Twist>("hop", qos::reliable(10)).expect("sub");
    probe
        .wait_for_subscriber(&hop_pub, Duration::from_secs(10))
        .await
        .expect("hop matched");
    let mut hs = Box::pin(hop_sub.async_stream());
    let h = hop_pub.clone();
    let mut base = measure(
        move |vx| {
            let h = h.clone();
            Box::pin(async move {
                let _ = h.async_publish(Twist::planar(vx, 0.0, 0.0)).await;
            })
        },
        &mut hs,
        |m: &Twist, vx| m.linear.x == vx,
    )
    .await;

    let (o50, o99) = (pct(&mut ours, 0.5), pct(&mut ours, 0.99));
    let (b50, b99) = (pct(&mut base, 0.5), pct(&mut base, 0.99));
    println!(
        "cmd_vel -> wheel_commands over DDS loopback ({} samples): p50 {o50:.3} ms, p99 {o99:.3} ms",
        ours.len()
    );
    println!(
        "baseline one DDS hop (Twist, {} samples): p50 {b50:.3} ms, p99 {b99:.3} ms",
        base.len()
    );
    println!(
        "ratio ours / (2 x one hop): p50 {:.2}, p99 {:.2}",
        o50 / (2.0 * b50),
        o99 / (2.0 * b99)
    );
}
