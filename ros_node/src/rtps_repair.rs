//! Repairs, on its way out, the one malformed RTPS submessage rustdds 0.15.1 writes: a DATA_FRAG
//! that carries inline QoS gets a stray `0x01` byte (speedy's tag of an `Option`) in front of
//! its parameter list, which its `octetsToNextHeader` does not count.
//!
//! # Why here
//! Only service replies carry inline QoS (the related sample identity of the Enhanced mapping),
//! so every service reply and action response larger than one datagram's budget (~1.3 KB on a
//! 1400-MTU link: `ros2 param dump`, a 500-pose ComputePathToPose result) reached Fast DDS
//! malformed and was lost; worse, the reliable reply reader NACKs the bad sample forever and
//! holds every later reply of that writer behind it, so the service went deaf. The bug is in
//! `DataFrag::write_to` of rustdds 0.15.1, the newest release; no setting avoids it and a resent
//! copy is malformed the same way. `tests/ros_peer_params.rs` sends a 100 KB reply to rclpy
//! through it.
//!
//! # How
//! rustdds sends every datagram with `sendto(2)` (std's `UdpSocket::send_to`). This module
//! defines that C symbol in our binary, so the static linker binds every call in the executable
//! to it (an executable's definition takes precedence over libc's). A datagram that is not an
//! RTPS message from rustdds's vendor id, or that has no such DATA_FRAG, is passed to the system
//! call untouched (one 4-byte compare for non-RTPS traffic); otherwise a copy with the stray
//! bytes removed is sent. A byte is removed only when the whole submessage then parses: the tag
//! is `0x01`, a complete parameter list ending in PID_SENTINEL follows it, and the next
//! submessage (or the end of the datagram) starts exactly where the repaired one ends. A fixed
//! rustdds writes no stray byte, and nothing is changed then.
//!
//! Call [`ensure_linked`] once (`NodeRuntime::new` does) so the linker keeps this object file.
//! Linux only (elsewhere [`ensure_linked`] does nothing and no datagram is changed).

/// RTPS submessage id of DATA_FRAG.
const DATA_FRAG: u8 = 0x16;
/// Flags: E (little endian) and Q (inline QoS present).
const FLAG_E: u8 = 0x01;
const FLAG_Q: u8 = 0x02;
/// Bytes of the DATA_FRAG body before its inline QoS (extraFlags .. sampleSize).
const DATA_FRAG_FIXED_BODY: usize = 32;
/// The parameter list terminator.
const PID_SENTINEL: u16 = 0x0001;
/// RTPS message header: "RTPS", version (2), vendor id (2), GUID prefix (12).
const RTPS_HEADER: usize = 20;
/// rustdds's vendor id (Atostek).
const RUSTDDS_VENDOR: [u8; 2] = [0x01, 0x12];

fn read_u16(b: &[u8], at: usize, little: bool) -> Option<u16> {
    let s: [u8; 2] = b.get(at..at + 2)?.try_into().ok()?;
    Some(if little {
        u16::from_le_bytes(s)
    } else {
        u16::from_be_bytes(s)
    })
}

/// Length of a parameter list starting at `at` (through its sentinel), if one is there whole.
fn parameter_list_len(b: &[u8], at: usize, little: bool) -> Option<usize> {
    let mut p = at;
    loop {
        let pid = read_u16(b, p, little)?;
        let len = read_u16(b, p + 2, little)? as usize;
        p += 4 + len;
        if p > b.len() {
            return None;
        }
        if pid == PID_SENTINEL {
            return Some(p - at);
        }
    }
}

/// True when a submessage header can start at `at` (or `at` is the end of the datagram).
fn boundary(b: &[u8], at: usize) -> bool {
    at == b.len() || (at + 4 <= b.len() && b[at] != 0)
}

/// The offsets of the stray bytes in `datagram` (empty when it needs no repair).
pub fn stray_bytes(datagram: &[u8]) -> Vec<usize> {
    let mut stray = Vec::new();
    if datagram.len() < RTPS_HEADER || &datagram[..4] != b"RTPS" || datagram[6..8] != RUSTDDS_VENDOR {
        return stray;
    }
    let mut at = RTPS_HEADER;
    while at + 4 <= datagram.len() {
        let (id, flags) = (datagram[at], datagram[at + 1]);
        let little = flags & FLAG_E != 0;
        let Some(declared) = read_u16(datagram, at + 2, little).map(usize::from) else {
            break;
        };
        // 0 = "to the end of the message" for the last submessage.
        let mut end = if declared == 0 {
            datagram.len()
        } else {
            at + 4 + declared
        };
        if id == DATA_FRAG && flags & FLAG_Q != 0 && declared != 0 {
            let tag = at + 4 + DATA_FRAG_FIXED_BODY;
            let repaired = datagram.get(tag) == Some(&0x01)
                && parameter_list_len(datagram, tag + 1, little).is_some_and(|n| tag + 1 + n <= end + 1)
                && boundary(datagram, end + 1);
            if repaired {
                stray.push(tag);
                end += 1;
            }
        }
        if end > datagram.len() {
            break;
        }
        at = end;
    }
    stray
}

/// `datagram` without its stray bytes, or `None` when it needs no repair.
pub fn repaired(datagram: &[u8]) -> Option<Vec<u8>> {
    let stray = stray_bytes(datagram);
    if stray.is_empty() {
        return None;
    }
    let mut out = Vec::with_capacity(datagram.len() - stray.len());
    let mut from = 0;
    for s in stray {
        out.extend_from_slice(&datagram[from..s]);
        from = s + 1;
    }
    out.extend_from_slice(&datagram[from..]);
    Some(out)
}

#[cfg(target_os = "linux")]
mod imp {
    use std::sync::atomic::{AtomicU64, Ordering};

    static REPAIRED: AtomicU64 = AtomicU64::new(0);

    /// `sendto(2)`, with rustdds's malformed DATA_FRAGs repaired (see the module docs).
    ///
    /// # Safety
    /// libc's contract: `buf` points to `len` readable bytes, `addr` to `addrlen` bytes.
    #[no_mangle]
    pub unsafe extern "C" fn sendto(
        fd: libc::c_int,
        buf: *const libc::c_void,
        len: libc::size_t,
        flags: libc::c_int,
        addr: *const libc::sockaddr,
        addrlen: libc::socklen_t,
    ) -> libc::ssize_t {
        // SAFETY: the caller's contract.
        let bytes = unsafe { std::slice::from_raw_parts(buf.cast::<u8>(), len) };
        let fixed = if len >= 4 && &bytes[..4] == b"RTPS" {
            super::repaired(bytes)
        } else {
            None
        };
        let (ptr, n) = match &fixed {
            Some(v) => (v.as_ptr().cast::<libc::c_void>(), v.len()),
            None => (buf, len),
        };
        // SAFETY: a valid buffer of `n` bytes; the rest as given.
        let sent = unsafe { libc::syscall(libc::SYS_sendto, fd, ptr, n, flags, addr, addrlen) } as libc::ssize_t;
        match fixed {
            // Report the caller's length, so it sees its whole datagram sent.
            Some(v) if sent == v.len() as libc::ssize_t => {
                REPAIRED.fetch_add(1, Ordering::Relaxed);
                len as libc::ssize_t
            }
            _ => sent,
        }
    }

    /// Keeps this object in the link.
    pub fn ensure_linked() {
        let f: unsafe extern "C" fn(
            libc::c_int,
            *const libc::c_void,
            libc::size_t,
            libc::c_int,
            *const libc::sockaddr,
            libc::socklen_t,
        ) -> libc::ssize_t = sendto;
        std::hint::black_box(f);
    }

    /// Datagrams repaired since start.
    pub fn repaired_datagrams() -> u64 {
        REPAIRED.load(Ordering::Relaxed)
    }
}

#[cfg(target_os = "linux")]
pub use imp::{ensure_linked, repaired_datagrams};

/// No-op off Linux.
#[cfg(not(target_os = "linux"))]
pub fn ensure_linked() {}
/// Always 0 off Linux.
#[cfg(not(target_os = "linux"))]
pub fn repaired_datagrams() -> u64 {
    0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An RTPS message: header, INFO_TS, then a DATA_FRAG with inline QoS as rustdds 0.15.1
    /// writes it (`stray` adds the tag byte), then optionally a HEARTBEAT.
    fn message(stray: bool, trailing_heartbeat: bool) -> Vec<u8> {
        let mut m = b"RTPS".to_vec();
        m.extend([2, 4]);
        m.extend(RUSTDDS_VENDOR);
        m.extend([7u8; 12]);
        // INFO_TS, little endian, 8 bytes of time.
        m.extend([0x09, 0x01, 8, 0]);
        m.extend([1u8; 8]);
        // DATA_FRAG body.
        let mut body = vec![0, 0, 28, 0];
        body.extend([0u8; 4]); // reader
        body.extend([0, 0, 3, 0xc3]); // writer
        body.extend([0, 0, 0, 0, 5, 0, 0, 0]); // sn
        body.extend([1, 0, 0, 0]); // fragmentStartingNum
        body.extend([1, 0]); // fragmentsInSubmessage
        body.extend([0, 1]); // fragmentSize 256
        body.extend([0x4c, 0x05, 0, 0]); // sampleSize
        assert_eq!(body.len(), DATA_FRAG_FIXED_BODY);
        let mut qos = vec![0x83, 0x00, 24, 0];
        qos.extend([9u8; 24]); // related sample identity
        qos.extend([0x01, 0x00, 0, 0]); // sentinel
        let payload = vec![0xabu8; 256];
        let declared = body.len() + qos.len() + payload.len();
        m.extend([DATA_FRAG, FLAG_E | FLAG_Q]);
        m.extend((declared as u16).to_le_bytes());
        m.extend(body);
        if stray {
            m.push(0x01);
        }
        m.extend(qos);
        m.extend(payload);
        if trailing_heartbeat {
            m.extend([0x07, 0x01, 28, 0]);
            m.extend([5u8; 28]);
        }
        m
    }

    #[test]
    fn the_stray_tag_is_removed_and_the_message_becomes_the_well_formed_one() {
        for hb in [false, true] {
            let bad = message(true, hb);
            let good = message(false, hb);
            assert_eq!(repaired(&bad).as_deref(), Some(&good[..]), "heartbeat after: {hb}");
            assert_eq!(repaired(&good), None, "a well-formed message is left alone");
        }
    }

    #[test]
    fn other_traffic_is_never_touched() {
        let mut foreign = message(true, false);
        foreign[6..8].copy_from_slice(&[0x01, 0x0f]); // Fast DDS's vendor id
        assert_eq!(repaired(&foreign), None);
        assert_eq!(repaired(b"not rtps at all, just bytes"), None);
        let bad = message(true, false);
        for cut in 0..bad.len() {
            // A truncated datagram is never "repaired" into something else; no panic either.
            let _ = repaired(&bad[..cut]);
        }
        // A 0x01 that is the real first byte of a parameter list is not a stray tag.
        let mut pid1 = message(false, false);
        let tag = RTPS_HEADER + 12 + 4 + DATA_FRAG_FIXED_BODY;
        pid1[tag] = 0x01; // PID 0x0001 = sentinel with length 24: not followed by a full list + boundary
        assert_eq!(repaired(&pid1), None);
    }
}
