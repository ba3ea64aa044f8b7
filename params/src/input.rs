//! Bounded reading of input files (scenarios, parameter files): regular files only, a size limit
//! checked before anything is read, and a nesting-depth check that rejects pathological YAML in
//! one linear pass before the parser sees it (100,000 nested `[` took a YAML parser 49 s to
//! refuse; `/dev/zero` or a FIFO given as a file would be read forever or block).

use std::io::Read;
use std::path::Path;
use thiserror::Error;

/// Why an input file was refused before parsing. Messages name the limit.
#[derive(Debug, Error)]
pub enum InputError {
    /// The path is not a regular file (a FIFO, a device such as `/dev/zero`, a directory).
    #[error("not a regular file ({kind}); only regular files are read")]
    NotRegularFile {
        /// What it is instead.
        kind: &'static str,
    },
    /// The file is larger than the limit.
    #[error("{size_bytes} bytes is larger than the limit of {limit_bytes} bytes")]
    TooLarge {
        /// The file's size (or the bytes read before stopping).
        size_bytes: u64,
        /// The limit.
        limit_bytes: u64,
    },
    /// Collections nest deeper than the limit.
    #[error("line {line}: nesting deeper than the limit of {limit} levels")]
    TooDeep {
        /// 1-based line where the limit was passed.
        line: usize,
        /// The limit.
        limit: usize,
    },
    /// The file is not UTF-8 text.
    #[error("not UTF-8 text")]
    NotUtf8,
    /// The OS refused (missing file, permissions).
    #[error("{0}")]
    Io(std::io::Error),
}

/// Reads a regular file of at most `limit_bytes` as UTF-8 text.
pub fn read_text_file(path: &Path, limit_bytes: u64) -> Result<String, InputError> {
    let meta = std::fs::metadata(path).map_err(InputError::Io)?;
    let ft = meta.file_type();
    if !ft.is_file() {
        return Err(InputError::NotRegularFile { kind: file_kind(&ft) });
    }
    if meta.len() > limit_bytes {
        return Err(InputError::TooLarge {
            size_bytes: meta.len(),
            limit_bytes,
        });
    }
    let file = std::fs::File::open(path).map_err(InputError::Io)?;
    // The file may grow between the check and the read: never read past the limit.
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limit_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(InputError::Io)?;
    if bytes.len() as u64 > limit_bytes {
        return Err(InputError::TooLarge {
            size_bytes: bytes.len() as u64,
            limit_bytes,
        });
    }
    String::from_utf8(bytes).map_err(|_| InputError::NotUtf8)
}

fn file_kind(ft: &std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if ft.is_fifo() {
            return "a FIFO";
        }
        if ft.is_char_device() {
            return "a character device";
        }
        if ft.is_block_device() {
            return "a block device";
        }
        if ft.is_socket() {
            return "a socket";
        }
    }
    if ft.is_dir() {
        "a directory"
    } else {
        "not a regular file"
    }
}

/// Checks that YAML `text` nests at most `limit` levels: flow collections (`[`, `{` outside
/// quotes and comments) plus block levels (increasing indentation, `- ` items). A linear scan
/// that over-counts rather than under-counts, so a legitimate file well below the limit passes.
pub fn check_yaml_depth(text: &str, limit: usize) -> Result<(), InputError> {
    let mut indents: Vec<usize> = Vec::new();
    let mut flow = 0usize;
    for (i, line) in text.lines().enumerate() {
        let too_deep = || InputError::TooDeep { line: i + 1, limit };
        let body = line.trim_start_matches(' ');
        if flow == 0 && !(body.is_empty() || body.starts_with('#')) {
            let indent = line.len() - body.len();
            while indents.last().is_some_and(|&top| top >= indent) {
                indents.pop();
            }
            indents.push(indent);
            // `- - - x` opens one block level per dash on the same line.
            let dashes = body.split_inclusive("- ").take_while(|s| *s == "- ").count();
            if indents.len() + dashes > limit {
                return Err(too_deep());
            }
        }
        let mut quote: Option<char> = None;
        for c in body.chars() {
            match (quote, c) {
                (Some(q), c) if c == q => quote = None,
                (Some(_), _) => {}
                (None, '"' | '\'') => quote = Some(c),
                (None, '#') => break,
                (None, '[' | '{') => {
                    flow += 1;
                    if indents.len() + flow > limit {
                        return Err(too_deep());
                    }
                }
                (None, ']' | '}') => flow = flow.saturating_sub(1),
                _ => {}
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_and_fifos_are_refused_without_reading() {
        let e = read_text_file(Path::new("/dev/zero"), 1 << 20).expect_err("a device");
        assert!(
            matches!(
                e,
                InputError::NotRegularFile {
                    kind: "a character device"
                }
            ),
            "{e}"
        );
        let e = read_text_file(Path::new("/"), 1 << 20).expect_err("a directory");
        assert!(e.to_string().contains("a directory"), "{e}");
    }

    #[test]
    fn a_file_over_the_limit_names_both_sizes() {
        let dir = std::env::temp_dir().join(format!("omninav_input_{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("tmp");
        let p = dir.join("big.yaml");
        std::fs::write(&p, vec![b'a'; 2000]).expect("write");
        let e = read_text_file(&p, 1000).expect_err("too big");
        assert_eq!(e.to_string(), "2000 bytes is larger than the limit of 1000 bytes");
        assert_eq!(read_text_file(&p, 2000).expect("at the limit").len(), 2000);
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn deep_flow_nesting_is_refused_at_once_and_quotes_do_not_count() {
        let deep = "a: ".to_string() + &"[".repeat(100_000);
        let e = check_yaml_depth(&deep, 64).expect_err("deep");
        assert!(matches!(e, InputError::TooDeep { line: 1, limit: 64 }), "{e}");
        check_yaml_depth("a: \"[[[[[[[[\" # [[[[[[[[[\nb: [1, [2, 3]]\n", 4).expect("quoted / commented brackets");
    }

    #[test]
    fn block_nesting_counts_indentation_levels() {
        let mut s = String::new();
        for d in 0..10 {
            s.push_str(&" ".repeat(2 * d));
            s.push_str(&format!("k{d}:\n"));
        }
        check_yaml_depth(&s, 10).expect("ten levels");
        let e = check_yaml_depth(&s, 9).expect_err("over nine");
        assert!(matches!(e, InputError::TooDeep { line: 10, .. }), "{e}");
        let shipped = include_str!("../../scenarios/paper_corridor.yaml");
        check_yaml_depth(shipped, 16).expect("a real scenario is shallow");
    }
}
