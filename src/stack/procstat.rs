//! CPU time and memory of this process from /proc (Linux): the whole in-process stack's cost.

use std::time::Instant;

/// A reading of this process's CPU time and memory.
#[derive(Debug, Clone, Copy)]
pub struct ProcSample {
    /// When it was taken.
    pub at: Instant,
    /// User + system CPU time so far (s).
    pub cpu_s: f64,
    /// Resident set size now (KiB).
    pub rss_kib: u64,
    /// Peak resident set size (VmHWM, KiB).
    pub hwm_kib: u64,
    /// Threads now.
    pub threads: u64,
}

/// Reads /proc/self/stat and /proc/self/status; None when /proc is not there.
pub fn sample() -> Option<ProcSample> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the parenthesised command name; utime and stime are fields 14 and 15 (1-based).
    let rest = &stat[stat.rfind(')')? + 2..];
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let field = |k: &str| {
        status
            .lines()
            .find_map(|l| l.strip_prefix(k))
            .and_then(|v| v.split_whitespace().next())
            .and_then(|v| v.parse::<u64>().ok())
            .unwrap_or(0)
    };
    Some(ProcSample {
        at: Instant::now(),
        // USER_HZ is 100 on every Linux ABI we run on.
        cpu_s: ticks / 100.0,
        rss_kib: field("VmRSS:"),
        hwm_kib: field("VmHWM:"),
        threads: field("Threads:"),
    })
}

/// Mean CPU use between two samples, in cores (1.0 = one core busy).
pub fn cpu_cores(from: &ProcSample, to: &ProcSample) -> f64 {
    let wall = to.at.duration_since(from.at).as_secs_f64();
    if wall > 0.0 {
        (to.cpu_s - from.cpu_s) / wall
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn reads_this_process() {
        let a = super::sample().expect("/proc is there on Linux");
        let mut x = 0u64;
        for i in 0..20_000_000u64 {
            x = x.wrapping_mul(31).wrapping_add(i);
        }
        std::hint::black_box(x);
        let b = super::sample().expect("/proc");
        assert!(b.cpu_s >= a.cpu_s && a.hwm_kib > 0 && a.threads >= 1);
    }
}
