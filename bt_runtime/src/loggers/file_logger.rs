//! `FileLogger2`: writes status transitions to a `.btlog` file (BT.CPP's format, replayable in Groot2).
//!
//! The tick thread only appends 9 bytes to a pre-allocated buffer under a mutex that the writer
//! thread holds just long enough to swap buffers (as BT.CPP's FileLogger2, which queues
//! transitions for a writer thread): no system call, no allocation and no waiting on I/O during a
//! tick. The writer thread wakes every 10 ms, writes what has accumulated and flushes.
//! I/O errors are kept and returned by [`FileLogger2::flush`] / [`FileLogger2::finish`]; logging
//! stops after the first one (the tree keeps running).

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use super::btlog::{write_header, BtlogError, TransitionRecord, RECORD_LEN};

/// How often the writer thread writes buffered transitions out.
pub const WRITE_PERIOD: Duration = Duration::from_millis(10);
/// Initial buffer capacity, in transitions (the buffer grows if a burst exceeds it).
const INITIAL_RECORDS: usize = 8192;

struct Shared {
    pending: Mutex<Vec<u8>>,
    sink: Mutex<Sink>,
    stop: AtomicBool,
    wake: Condvar,
}

struct Sink {
    out: Box<dyn Write + Send>,
    spare: Vec<u8>,
    error: Option<std::io::Error>,
}

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    // A panic while holding one of these locks cannot leave the data inconsistent (plain bytes).
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

impl Shared {
    /// Move pending bytes to the sink and write them; `flush` also flushes the writer.
    fn drain(&self, flush: bool) {
        let mut sink = lock(&self.sink);
        let sink = &mut *sink;
        {
            let mut pending = lock(&self.pending);
            std::mem::swap(&mut *pending, &mut sink.spare);
        }
        if sink.error.is_none() && !sink.spare.is_empty() {
            if let Err(e) = sink.out.write_all(&sink.spare) {
                sink.error = Some(e);
            }
        }
        sink.spare.clear();
        if flush && sink.error.is_none() {
            if let Err(e) = sink.out.flush() {
                sink.error = Some(e);
            }
        }
    }

    fn take_error(&self) -> Result<(), BtlogError> {
        match lock(&self.sink).error.take() {
            Some(e) => Err(BtlogError::Io(e)),
            None => Ok(()),
        }
    }
}

/// Writes a `.btlog`. Create it with the tree's XML (see `loggers::tree_xml`), feed it
/// transitions with [`FileLogger2::record`] (or register it as the tree's observer), and call
/// [`FileLogger2::finish`] (or drop it) at the end.
pub struct FileLogger2 {
    shared: Arc<Shared>,
    thread: Option<JoinHandle<()>>,
    /// Clock time that corresponds to the header's first timestamp.
    clock_base: Duration,
}

impl std::fmt::Debug for FileLogger2 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FileLogger2")
            .field("clock_base", &self.clock_base)
            .finish_non_exhaustive()
    }
}

impl FileLogger2 {
    /// Create `path` (which must end in `.btlog`, as BT.CPP and Groot2 require) and write the header.
    /// `clock_now` is the tree clock's current time: transitions are stored relative to it, and
    /// the header records the wall-clock time of this call.
    pub fn create(path: &Path, tree_xml: &str, clock_now: Duration) -> Result<Self, BtlogError> {
        if path.extension().and_then(|e| e.to_str()) != Some("btlog") {
            return Err(BtlogError::BadExtension(path.display().to_string()));
        }
        let file = File::create(path)?;
        Self::with_writer(Box::new(BufWriter::new(file)), tree_xml, clock_now, wall_clock_us())
    }

    /// Same, on any writer, with an explicit first timestamp (µs since the UNIX epoch) for the header.
    pub fn with_writer(
        mut out: Box<dyn Write + Send>,
        tree_xml: &str,
        clock_now: Duration,
        first_timestamp_us: i64,
    ) -> Result<Self, BtlogError> {
        write_header(&mut *out, tree_xml, first_timestamp_us)?;
        out.flush()?;
        let shared = Arc::new(Shared {
            pending: Mutex::new(Vec::with_capacity(INITIAL_RECORDS * RECORD_LEN)),
            sink: Mutex::new(Sink {
                out,
                spare: Vec::with_capacity(INITIAL_RECORDS * RECORD_LEN),
                error: None,
            }),
            stop: AtomicBool::new(false),
            wake: Condvar::new(),
        });
        let worker = Arc::clone(&shared);
        let thread = std::thread::Builder::new()
            .name("btlog-writer".to_owned())
            .spawn(move || {
                while !worker.stop.load(Ordering::Acquire) {
                    {
                        let guard = lock(&worker.pending);
                        let _unused = worker.wake.wait_timeout(guard, WRITE_PERIOD);
                    }
                    worker.drain(true);
                }
            })?;
        Ok(FileLogger2 {
            shared,
            thread: Some(thread),
            clock_base: clock_now,
        })
    }

    /// Record that node `uid` changed to status `status_code` at clock time `timestamp`.
    /// Never blocks on I/O and does not allocate in steady state.
    pub fn record(&self, timestamp: Duration, uid: u16, status_code: u8) {
        let offset_us = u64::try_from(timestamp.saturating_sub(self.clock_base).as_micros()).unwrap_or(u64::MAX);
        let bytes = TransitionRecord {
            offset_us,
            uid,
            status: status_code,
        }
        .encode();
        lock(&self.shared.pending).extend_from_slice(&bytes);
    }

    /// Write everything recorded so far and flush the file; reports an earlier I/O error if any.
    pub fn flush(&self) -> Result<(), BtlogError> {
        self.shared.drain(true);
        self.shared.take_error()
    }

    /// Stop the writer thread, write everything and flush.
    pub fn finish(mut self) -> Result<(), BtlogError> {
        self.stop();
        self.shared.take_error()
    }

    fn stop(&mut self) {
        self.shared.stop.store(true, Ordering::Release);
        self.shared.wake.notify_all();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
        self.shared.drain(true);
    }
}

impl Drop for FileLogger2 {
    fn drop(&mut self) {
        self.stop();
    }
}

/// Microseconds since the UNIX epoch, now (0 if the system clock is before 1970).
pub fn wall_clock_us() -> i64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| i64::try_from(d.as_micros()).unwrap_or(i64::MAX))
        .unwrap_or(0)
}

impl FileLogger2 {
    /// A logger of `tree` to `path` (`.btlog`): header from [`super::tree_xml`], transitions
    /// relative to the tree clock's current time. `factory` supplies the `<TreeNodesModel>`.
    pub fn for_tree(
        path: &Path,
        tree: &crate::tree::Tree,
        factory: Option<&crate::factory::Factory>,
    ) -> Result<Self, BtlogError> {
        Self::create(path, &super::tree_xml(tree, factory), tree.clock().now())
    }
}

/// Registered as a tree observer, the logger records every transition, IDLE included (as BT.CPP's
/// FileLogger2, which enables transitions to IDLE).
impl crate::observer::TreeObserver for FileLogger2 {
    fn on_transition(
        &mut self,
        timestamp: Duration,
        uid: u16,
        _path: &str,
        _prev: crate::status::NodeStatus,
        new: crate::status::NodeStatus,
    ) {
        self.record(timestamp, uid, new.code());
    }

    fn flush(&mut self) {
        let _ = FileLogger2::flush(self);
    }
}
