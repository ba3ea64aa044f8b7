//! Debug dumps of the frame tree: YAML per frame (as tf2's `allFramesAsYAML`, for `--help`
//! output, logs and the adapter's `tf2_frames`-style service) and one line per frame.

use crate::buffer::TfBuffer;
use crate::time::Time;
use std::fmt::Write;

/// A YAML single-quoted scalar: any name a peer sends stays one scalar.
fn quoted(s: &str) -> String {
    format!("'{}'", s.replace('\'', "''"))
}

impl TfBuffer {
    /// Every frame with a parent, sorted by name, as YAML: parent, broadcaster (authority),
    /// whether static, rate (Hz, from the history), newest and oldest stamps, history length
    /// and sample count; with `now`, also the delay of the newest sample behind it.
    pub fn frames_as_yaml(&self, now: Option<Time>) -> String {
        let mut frames: Vec<_> = self
            .frames
            .iter()
            .filter_map(|f| f.edge.as_ref().map(|e| (f.name.as_str(), e)))
            .collect();
        frames.sort_by_key(|(name, _)| *name);
        let mut out = String::new();
        if frames.is_empty() {
            out.push_str("{}\n");
        }
        for (name, edge) in frames {
            let h = &edge.history;
            let (latest, oldest) = (h.latest().stamp, h.oldest().stamp);
            let span_s = latest.nanos_since(oldest) as f64 * 1e-9;
            let rate_hz = if span_s > 0.0 {
                (h.len() - 1) as f64 / span_s
            } else {
                0.0
            };
            let parent = &self.frames[h.latest().parent as usize].name;
            // writing to a String cannot fail
            let _ = writeln!(out, "{}:", quoted(name));
            let _ = writeln!(out, "  parent: {}", quoted(parent));
            let _ = writeln!(out, "  broadcaster: {}", quoted(&edge.authority));
            let _ = writeln!(out, "  static: {}", h.is_static());
            if !h.is_static() {
                let _ = writeln!(out, "  rate_hz: {rate_hz:.3}");
                let _ = writeln!(out, "  most_recent_transform: {latest}");
                let _ = writeln!(out, "  oldest_transform: {oldest}");
                let _ = writeln!(out, "  buffer_length_s: {span_s:.3}");
                let _ = writeln!(out, "  samples: {}", h.len());
                if let Some(now) = now {
                    let _ = writeln!(out, "  transform_delay_s: {:.3}", now.nanos_since(latest) as f64 * 1e-9);
                }
            }
        }
        out
    }

    /// One line per frame with a parent, sorted by name: "Frame X exists with parent Y." (tf2's
    /// `allFramesAsString`).
    pub fn all_frames_as_string(&self) -> String {
        let mut lines: Vec<String> = self
            .frames
            .iter()
            .filter_map(|f| {
                let e = f.edge.as_ref()?;
                let parent = &self.frames[e.history.latest().parent as usize].name;
                Some(format!("Frame {} exists with parent {}.\n", f.name, parent))
            })
            .collect();
        lines.sort();
        lines.concat()
    }
}
