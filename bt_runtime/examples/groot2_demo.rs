//! Serves a small ticking tree to Groot2 (no ROS): `cargo run -p bt_runtime --example groot2_demo
//! -- [PORT] [SECONDS]` (default 1667, run until stopped), then in Groot2 "Monitor" mode connect to
//! 127.0.0.1 on that port. The tree alternates a sleeping sequence and a retried failure so
//! statuses change every few hundred ms.

use std::time::{Duration, Instant};

use bt_runtime::loggers::{Groot2Publisher, Groot2Settings};
use bt_runtime::Factory;

const XML: &str = r#"<root BTCPP_format="4" main_tree_to_execute="Demo">
  <BehaviorTree ID="Demo">
    <Sequence name="cycle">
      <Script code="count := count + 1"/>
      <Sleep msec="400"/>
      <SubTree ID="Attempt" _autoremap="true"/>
      <Sleep msec="400"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Attempt">
    <Fallback>
      <ScriptCondition code="(count &amp; 1) == 0"/>
      <Sleep msec="300"/>
    </Fallback>
  </BehaviorTree>
</root>"#;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let port: u16 = args.next().map_or(Ok(1667), |a| a.parse())?;
    let seconds: Option<u64> = args.next().map(|a| a.parse()).transpose()?;
    let factory = Factory::new();
    let mut tree = factory.create_tree_from_text(XML, None)?;
    tree.set("count", 0i64);
    let groot = Groot2Publisher::bind(Groot2Settings::loopback(port))?;
    groot.attach_to(&mut tree, Some(&factory));
    println!("Groot2: connect to 127.0.0.1:{port} (PUB {})", port + 1);
    let start = Instant::now();
    while seconds.is_none_or(|s| start.elapsed() < Duration::from_secs(s)) {
        tree.tick_once()?;
        std::thread::sleep(Duration::from_millis(10));
    }
    Ok(())
}
