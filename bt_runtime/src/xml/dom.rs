//! A small located DOM built with quick-xml: elements keep the byte offset of their `<` and of
//! each attribute, so every diagnostic can say `file:line:column`. Never panics on bad input.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

/// Deepest element nesting accepted by default (deeper documents are rejected, not overflowed).
pub const MAX_DEPTH: usize = 256;

/// Structural limits checked while parsing (see [`crate::xml::loader::LoaderSettings`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Most attributes of one element.
    pub max_attributes: usize,
    /// Deepest element nesting.
    pub max_depth: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_attributes: 256,
            max_depth: MAX_DEPTH,
        }
    }
}

/// One attribute.
#[derive(Debug, Clone, PartialEq)]
pub struct Attr {
    /// Name as written.
    pub name: String,
    /// Unescaped value.
    pub value: String,
    /// Byte offset of the name in the file.
    pub offset: usize,
    /// Byte offset of the first character of the value (after the quote).
    pub value_offset: usize,
    /// The raw value contains no escapes or line breaks, so offsets inside it map 1:1.
    pub value_is_verbatim: bool,
}

/// One element.
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    /// Tag name.
    pub name: String,
    /// Attributes in order.
    pub attrs: Vec<Attr>,
    /// Child elements.
    pub children: Vec<Element>,
    /// Concatenated text content (trimmed).
    pub text: String,
    /// Index of the source file in the project.
    pub file: usize,
    /// Byte offset of `<`.
    pub offset: usize,
}

impl Element {
    /// The value of attribute `name`.
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs.iter().find(|a| a.name == name).map(|a| a.value.as_str())
    }
    /// The attribute `name`.
    pub fn attr_full(&self, name: &str) -> Option<&Attr> {
        self.attrs.iter().find(|a| a.name == name)
    }
}

/// A loaded file with a line index (built on the first [`SourceFile::line_col`]: a file
/// that loads without a diagnostic never needs it).
#[derive(Debug, Clone)]
pub struct SourceFile {
    /// Path as shown in diagnostics.
    pub display: String,
    /// Full path (for resolving includes), if it came from disk.
    pub path: Option<std::path::PathBuf>,
    /// The text.
    pub text: String,
    line_starts: std::sync::OnceLock<Vec<usize>>,
}

impl SourceFile {
    /// A file with `text`.
    pub fn new(display: String, path: Option<std::path::PathBuf>, text: String) -> Self {
        SourceFile {
            display,
            path,
            text,
            line_starts: std::sync::OnceLock::new(),
        }
    }

    /// Byte offsets of the line starts.
    fn line_starts(&self) -> &[usize] {
        self.line_starts.get_or_init(|| {
            std::iter::once(0)
                .chain(
                    self.text
                        .bytes()
                        .enumerate()
                        .filter(|(_, b)| *b == b'\n')
                        .map(|(i, _)| i + 1),
                )
                .collect()
        })
    }

    /// 1-based line and column (in characters) of byte `offset`.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line_starts = self.line_starts();
        let line = match line_starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i - 1,
        };
        let start = line_starts[line];
        let mut end = offset;
        while end > start && !self.text.is_char_boundary(end) {
            end -= 1;
        }
        let col = self.text.get(start..end).map_or(end - start, |s| s.chars().count());
        (line + 1, col + 1)
    }
}

/// A parse failure: byte offset and message.
#[derive(Debug, Clone, PartialEq)]
pub struct XmlError {
    /// Byte offset in the text.
    pub offset: usize,
    /// Message.
    pub message: String,
}

fn to_usize(p: u64) -> usize {
    usize::try_from(p).unwrap_or(usize::MAX)
}

fn find_attr_offset(text: &str, from: usize, limit: usize, name: &str) -> Option<usize> {
    let hay = text.get(from..limit.min(text.len()))?;
    let mut search = 0;
    while let Some(p) = hay[search..].find(name) {
        let at = search + p;
        let before_ok = at == 0 || hay.as_bytes()[at - 1].is_ascii_whitespace();
        let rest = hay[at + name.len()..].trim_start();
        if before_ok && rest.starts_with('=') {
            return Some(from + at);
        }
        search = at + name.len().max(1);
    }
    None
}

fn make_element(
    text: &str,
    file: usize,
    start: usize,
    end: usize,
    e: &BytesStart<'_>,
    limits: &Limits,
) -> Result<Element, XmlError> {
    let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
    // Count first without quick-xml's duplicate check, which is quadratic in the attributes.
    let count = e
        .attributes()
        .with_checks(false)
        .take(limits.max_attributes + 1)
        .count();
    if count > limits.max_attributes {
        return Err(XmlError {
            offset: start,
            message: format!(
                "<{name}> has more than {} attributes (LoaderSettings::max_attributes)",
                limits.max_attributes
            ),
        });
    }
    let mut attrs = Vec::with_capacity(count);
    let mut cursor = start + 1 + name.len();
    for a in e.attributes().with_checks(true) {
        let a = a.map_err(|err| XmlError {
            offset: start,
            message: format!("bad attribute in <{name}>: {err}"),
        })?;
        let aname = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        // The raw (escaped) value, a slice of `text`: only its length and bytes are looked at.
        let raw: &[u8] = &a.value;
        let value = match a.unescape_value() {
            Ok(v) => v.into_owned(),
            Err(err) => {
                return Err(XmlError {
                    offset: start,
                    message: format!("bad value of attribute `{aname}`: {err}"),
                })
            }
        };
        let offset = find_attr_offset(text, cursor, end, &aname).unwrap_or(start);
        // value starts after `name = "`.
        let value_offset = text
            .get(offset..end.min(text.len()))
            .and_then(|s| s.find(['"', '\'']))
            .map_or(offset, |q| offset + q + 1);
        cursor = (value_offset + raw.len()).max(cursor);
        let value_is_verbatim = !raw.iter().any(|&b| b == b'&' || b == b'\n');
        attrs.push(Attr {
            name: aname,
            value,
            offset,
            value_offset,
            value_is_verbatim,
        });
    }
    Ok(Element {
        name,
        attrs,
        children: Vec::new(),
        text: String::new(),
        file,
        offset: start,
    })
}

/// Parses `text` (file index `file`) into its root element, with the default [`Limits`].
pub fn parse(text: &str, file: usize) -> Result<Element, XmlError> {
    parse_with(text, file, &Limits::default())
}

/// Parses `text` (file index `file`) into its root element within `limits`.
pub fn parse_with(text: &str, file: usize, limits: &Limits) -> Result<Element, XmlError> {
    let mut reader = Reader::from_str(text);
    reader.config_mut().check_end_names = true;
    let mut stack: Vec<Element> = Vec::new();
    let mut root: Option<Element> = None;
    loop {
        let before = to_usize(reader.buffer_position());
        let ev = match reader.read_event() {
            Ok(ev) => ev,
            Err(err) => {
                return Err(XmlError {
                    offset: to_usize(reader.error_position()),
                    message: format!("malformed XML: {err}"),
                })
            }
        };
        let after = to_usize(reader.buffer_position());
        // `before` may point at whitespace skipped by the reader; move to the `<`.
        let start = text
            .get(before..after)
            .and_then(|s| s.find('<'))
            .map_or(before, |p| before + p);
        match ev {
            Event::Start(e) | Event::Empty(e) => {
                let is_empty = after > 1 && text.as_bytes().get(after - 2) == Some(&b'/');
                if stack.len() >= limits.max_depth {
                    return Err(XmlError {
                        offset: start,
                        message: format!(
                            "elements nested deeper than {} levels (LoaderSettings::max_depth)",
                            limits.max_depth
                        ),
                    });
                }
                let el = make_element(text, file, start, after, &e, limits)?;
                if root.is_some() && stack.is_empty() {
                    return Err(XmlError {
                        offset: start,
                        message: "more than one root element".into(),
                    });
                }
                if is_empty {
                    match stack.last_mut() {
                        Some(parent) => parent.children.push(el),
                        None => root = Some(el),
                    }
                } else {
                    stack.push(el);
                }
            }
            Event::End(_) => {
                let Some(el) = stack.pop() else {
                    return Err(XmlError {
                        offset: start,
                        message: "closing tag without an opening tag".into(),
                    });
                };
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => root = Some(el),
                }
            }
            Event::Text(t) => {
                if let Some(top) = stack.last_mut() {
                    let s = String::from_utf8_lossy(t.as_ref());
                    let s = s.trim();
                    if !s.is_empty() {
                        if !top.text.is_empty() {
                            top.text.push(' ');
                        }
                        top.text.push_str(s);
                    }
                } else if !String::from_utf8_lossy(t.as_ref()).trim().is_empty() {
                    return Err(XmlError {
                        offset: start,
                        message: "text outside the root element".into(),
                    });
                }
            }
            Event::CData(t) => {
                if let Some(top) = stack.last_mut() {
                    top.text.push_str(&String::from_utf8_lossy(t.as_ref()));
                }
            }
            Event::GeneralRef(r) => {
                if let Some(top) = stack.last_mut() {
                    let name = String::from_utf8_lossy(r.as_ref()).into_owned();
                    let ch = match name.as_str() {
                        "lt" => "<",
                        "gt" => ">",
                        "amp" => "&",
                        "quot" => "\"",
                        "apos" => "'",
                        _ => "",
                    };
                    top.text.push_str(ch);
                }
            }
            Event::Eof => break,
            Event::Comment(_) | Event::Decl(_) | Event::PI(_) | Event::DocType(_) => {}
        }
    }
    if let Some(open) = stack.last() {
        return Err(XmlError {
            offset: open.offset,
            message: format!("element <{}> is not closed before the end of the file", open.name),
        });
    }
    root.ok_or(XmlError {
        offset: 0,
        message: "no root element".into(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_of_elements_and_attributes() {
        let text = "<root a=\"1\">\n  <Seq  name=\"x\" b='2'/>\n</root>";
        let root = parse(text, 0).unwrap();
        let f = SourceFile::new("t".into(), None, text.into());
        assert_eq!(f.line_col(root.offset), (1, 1));
        let seq = &root.children[0];
        assert_eq!(f.line_col(seq.offset), (2, 3));
        assert_eq!(f.line_col(seq.attrs[0].offset), (2, 9));
        assert_eq!(f.line_col(seq.attrs[1].offset), (2, 18));
        assert_eq!(&text[seq.attrs[0].value_offset..seq.attrs[0].value_offset + 1], "x");
    }

    #[test]
    fn malformed_never_panics() {
        for bad in [
            "",
            "<",
            "<a>",
            "<a></b>",
            "</a>",
            "<a x=></a>",
            "<a/><b/>",
            "<a x=\"&bogus;\"/>",
            "<a>\u{0}</a>",
        ] {
            let _ = parse(bad, 0);
        }
        assert!(parse("<a></b>", 0).is_err());
        assert!(parse("<a>", 0).is_err());
    }
}
