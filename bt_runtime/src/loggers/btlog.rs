//! The `.btlog` file format of BT.CPP's `FileLogger2` (what Groot2 replays): encoder and reader.
//!
//! Layout (BT.CPP 4.x `src/loggers/bt_file_logger_v2.cpp`, protocol 1), all integers little-endian:
//!
//! | bytes            | content                                                                    |
//! |------------------|----------------------------------------------------------------------------|
//! | 18               | ASCII `BTCPP4-FileLogger2` (no terminator)                                 |
//! | 1                | protocol version, `0x01`                                                    |
//! | 4                | `N`: length of the tree XML, `i32`                                         |
//! | N                | the tree XML (`WriteTreeToXML(tree, metadata=true, builtin_models=true)`:  |
//! |                  | every node element has `_uid`; SubTree elements and `<BehaviorTree>` have  |
//! |                  | `_fullpath`; followed by `<TreeNodesModel>`)                               |
//! | 8                | first timestamp: microseconds since the UNIX epoch, `i64`                  |
//! | 9 × k            | transitions: 6 bytes time since the first timestamp in µs (the low 6 bytes |
//! |                  | of a `u64`), 2 bytes node uid `u16`, 1 byte new status (IDLE=0, RUNNING=1, |
//! |                  | SUCCESS=2, FAILURE=3, SKIPPED=4)                                           |
//!
//! Transitions to IDLE are recorded too (FileLogger2 enables them). The previous status is not
//! stored: Groot2 reconstructs it.

use std::io::{self, Write};

use thiserror::Error;

/// The 18 magic bytes at the start of every `.btlog` file.
pub const MAGIC: &[u8; 18] = b"BTCPP4-FileLogger2";
/// The protocol byte that follows the magic.
pub const PROTOCOL: u8 = 1;
/// Bytes per transition record.
pub const RECORD_LEN: usize = 9;
/// Largest time offset a record can hold (6 bytes of microseconds, about 8.9 years).
pub const MAX_OFFSET_US: u64 = (1 << 48) - 1;

/// One transition as stored in a `.btlog`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TransitionRecord {
    /// Microseconds since the file's first timestamp (saturated to [`MAX_OFFSET_US`] when written).
    pub offset_us: u64,
    /// The node's uid (the `_uid` attribute in the tree XML).
    pub uid: u16,
    /// The new status code (IDLE=0, RUNNING=1, SUCCESS=2, FAILURE=3, SKIPPED=4).
    pub status: u8,
}

impl TransitionRecord {
    /// The 9 bytes of this record.
    pub fn encode(&self) -> [u8; RECORD_LEN] {
        let mut out = [0u8; RECORD_LEN];
        let t = self.offset_us.min(MAX_OFFSET_US).to_le_bytes();
        out[..6].copy_from_slice(&t[..6]);
        out[6..8].copy_from_slice(&self.uid.to_le_bytes());
        out[8] = self.status;
        out
    }

    /// Decode 9 bytes.
    pub fn decode(b: &[u8; RECORD_LEN]) -> Self {
        let mut t = [0u8; 8];
        t[..6].copy_from_slice(&b[..6]);
        TransitionRecord {
            offset_us: u64::from_le_bytes(t),
            uid: u16::from_le_bytes([b[6], b[7]]),
            status: b[8],
        }
    }
}

/// Write the header: magic, protocol, XML length, XML, first timestamp.
pub fn write_header(w: &mut dyn Write, tree_xml: &str, first_timestamp_us: i64) -> Result<(), BtlogError> {
    let len = i32::try_from(tree_xml.len()).map_err(|_| BtlogError::XmlTooLarge(tree_xml.len()))?;
    w.write_all(MAGIC)?;
    w.write_all(&[PROTOCOL])?;
    w.write_all(&len.to_le_bytes())?;
    w.write_all(tree_xml.as_bytes())?;
    w.write_all(&first_timestamp_us.to_le_bytes())?;
    Ok(())
}

/// The contents of a `.btlog` file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Btlog {
    pub protocol: u8,
    pub tree_xml: String,
    /// Microseconds since the UNIX epoch.
    pub first_timestamp_us: i64,
    pub transitions: Vec<TransitionRecord>,
}

impl Btlog {
    /// Parse a whole file. A partial last record (a log cut while being written) is an error
    /// that says how many complete records were read.
    pub fn parse(bytes: &[u8]) -> Result<Btlog, BtlogError> {
        let header_len = MAGIC.len() + 1 + 4;
        if bytes.len() < header_len || &bytes[..MAGIC.len()] != MAGIC {
            return Err(BtlogError::BadMagic);
        }
        let protocol = bytes[MAGIC.len()];
        let len_at = MAGIC.len() + 1;
        let len = i32::from_le_bytes([bytes[len_at], bytes[len_at + 1], bytes[len_at + 2], bytes[len_at + 3]]);
        let len = usize::try_from(len).map_err(|_| BtlogError::Truncated {
            what: "tree XML",
            offset: len_at,
        })?;
        let xml_end = header_len.checked_add(len).filter(|&e| e <= bytes.len());
        let xml_end = xml_end.ok_or(BtlogError::Truncated {
            what: "tree XML",
            offset: header_len,
        })?;
        let tree_xml = std::str::from_utf8(&bytes[header_len..xml_end])
            .map_err(|_| BtlogError::XmlNotUtf8)?
            .to_owned();
        let ts: [u8; 8] =
            bytes
                .get(xml_end..xml_end + 8)
                .and_then(|s| s.try_into().ok())
                .ok_or(BtlogError::Truncated {
                    what: "first timestamp",
                    offset: xml_end,
                })?;
        let first_timestamp_us = i64::from_le_bytes(ts);
        let body = &bytes[xml_end + 8..];
        let mut chunks = body.chunks_exact(RECORD_LEN);
        let transitions: Vec<_> = chunks
            .by_ref()
            .map(|c| {
                let mut b = [0u8; RECORD_LEN];
                b.copy_from_slice(c);
                TransitionRecord::decode(&b)
            })
            .collect();
        if !chunks.remainder().is_empty() {
            return Err(BtlogError::PartialRecord {
                complete: transitions.len(),
                extra: chunks.remainder().len(),
            });
        }
        Ok(Btlog {
            protocol,
            tree_xml,
            first_timestamp_us,
            transitions,
        })
    }
}

/// Errors writing or reading a `.btlog`.
#[derive(Debug, Error)]
pub enum BtlogError {
    #[error("not a .btlog file: it does not start with 'BTCPP4-FileLogger2'")]
    BadMagic,
    #[error("truncated .btlog: the {what} at byte {offset} is incomplete")]
    Truncated { what: &'static str, offset: usize },
    #[error("the tree XML in the .btlog is not UTF-8")]
    XmlNotUtf8,
    #[error("truncated .btlog: {complete} complete transitions, then {extra} stray bytes")]
    PartialRecord { complete: usize, extra: usize },
    #[error("tree XML of {0} bytes is too large for a .btlog header")]
    XmlTooLarge(usize),
    #[error("the file logger's path must end in '.btlog' (Groot2 needs it), got '{0}'")]
    BadExtension(String),
    #[error("I/O error writing the .btlog: {0}")]
    Io(#[from] io::Error),
}
