//! SIGINT and SIGTERM trigger the shutdown signal (and do not kill the process) once
//! `Shutdown::trigger_on_signals` is installed, as `NodeRuntime::from_args` does.

use ros_node::Shutdown;
use std::process::Command;
use std::time::Duration;

#[tokio::test]
async fn sigint_and_sigterm_trigger_shutdown() {
    for sig in ["-INT", "-TERM"] {
        let s = Shutdown::new();
        s.trigger_on_signals().unwrap();
        assert!(!s.is_triggered());
        let status = Command::new("kill")
            .args([sig, &std::process::id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        tokio::time::timeout(Duration::from_secs(10), s.wait())
            .await
            .expect("signal did not trigger shutdown");
        assert!(s.is_triggered());
    }
}
