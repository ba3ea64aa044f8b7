//! A text logger of transitions in the style of BT.CPP's `StdCoutLogger`:
//! `[1.250]: MoveBase                  RUNNING -> SUCCESS`.

use std::collections::HashMap;
use std::io::{self, Write};
use std::time::Duration;

use crate::observer::TreeObserver;
use crate::status::NodeStatus;
use crate::tree::Tree;

/// Prints one line per transition to a writer (stdout by default). Like BT.CPP it hides
/// transitions to IDLE unless `show_idle`, shows the node's instance name padded to 25 columns
/// (or its full path when `full_paths`), and colours statuses when `colored`. The timestamp is the
/// tree clock's, in seconds with millisecond precision. Write errors are ignored (a logger must
/// not stop the tree).
pub struct TextLogger<W: Write + Send = io::Stdout> {
    out: W,
    names: HashMap<u16, String>,
    /// Print transitions to IDLE too.
    pub show_idle: bool,
    /// ANSI colours (BT.CPP: green SUCCESS, red FAILURE, yellow RUNNING, blue SKIPPED, cyan IDLE).
    pub colored: bool,
    /// Print full paths (`Main/Sub/Action`) instead of instance names.
    pub full_paths: bool,
}

impl<W: Write + Send> std::fmt::Debug for TextLogger<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TextLogger")
            .field("show_idle", &self.show_idle)
            .field("colored", &self.colored)
            .field("full_paths", &self.full_paths)
            .finish_non_exhaustive()
    }
}

impl TextLogger<io::Stdout> {
    /// A logger of `tree` to stdout, coloured, hiding IDLE transitions (BT.CPP's defaults).
    pub fn stdout(tree: &Tree) -> Self {
        let mut l = TextLogger::new(io::stdout(), tree);
        l.colored = true;
        l
    }
}

impl<W: Write + Send> TextLogger<W> {
    /// A logger of `tree` to `out`, without colours, hiding IDLE transitions.
    pub fn new(out: W, tree: &Tree) -> Self {
        let names = tree.nodes().map(|n| (n.uid, n.name.to_owned())).collect();
        TextLogger {
            out,
            names,
            show_idle: false,
            colored: false,
            full_paths: false,
        }
    }

    /// The writer back (e.g. a `Vec<u8>` in tests).
    pub fn into_inner(self) -> W {
        self.out
    }

    /// The status text, coloured when asked.
    pub fn status_text(&self, s: NodeStatus) -> &'static str {
        if !self.colored {
            return s.as_str();
        }
        match s {
            NodeStatus::Success => "\x1b[32mSUCCESS\x1b[0m",
            NodeStatus::Failure => "\x1b[31mFAILURE\x1b[0m",
            NodeStatus::Running => "\x1b[33mRUNNING\x1b[0m",
            NodeStatus::Skipped => "\x1b[34mSKIPPED\x1b[0m",
            NodeStatus::Idle => "\x1b[36mIDLE\x1b[0m",
        }
    }

    fn line(&mut self, timestamp: Duration, uid: u16, path: &str, prev: NodeStatus, new: NodeStatus) -> io::Result<()> {
        let name = if self.full_paths {
            path
        } else {
            self.names.get(&uid).map_or(path, String::as_str)
        };
        let (p, n) = (self.status_text(prev), self.status_text(new));
        writeln!(self.out, "[{:.3}]: {name:<25} {p} -> {n}", timestamp.as_secs_f64())
    }
}

impl<W: Write + Send> TreeObserver for TextLogger<W> {
    fn on_transition(&mut self, timestamp: Duration, uid: u16, path: &str, prev: NodeStatus, new: NodeStatus) {
        if new == NodeStatus::Idle && !self.show_idle {
            return;
        }
        let _ = self.line(timestamp, uid, path, prev, new);
    }

    fn flush(&mut self) {
        let _ = self.out.flush();
    }
}
