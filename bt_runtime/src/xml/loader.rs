//! Reading tree files into a [`Project`]: `<root>`, `<include path>` (relative to the including
//! file), `<BehaviorTree ID>`s, `main_tree_to_execute`, `<TreeNodesModel>`, and the BT.CPP v3
//! aliases (loaded with a warning).

use std::collections::HashSet;
use std::io::Read;
use std::path::{Path, PathBuf};

use thiserror::Error;

use crate::error::{Diagnostic, Severity};
use crate::model::NodeModel;
use crate::status::NodeKind;
use crate::xml::dom::{self, Element, SourceFile};

/// Bounds on what the loader reads, so a hostile or mistaken input (a FIFO, `/dev/zero`, a 50 MB
/// file, 100,000 attributes, 100,000 nested elements) is refused at once with a located error
/// naming the limit, instead of blocking or exhausting memory. One struct for files, text and
/// `<include>`d files alike.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LoaderSettings {
    /// Largest tree file (and largest XML text) read, in bytes. Only regular files are read: a
    /// FIFO, a device or a directory is refused before it is opened. Allowed: 1 ..= 1 GiB.
    pub max_file_bytes: u64,
    /// Most attributes of one element. Allowed: 1 ..= 65,536.
    pub max_attributes: usize,
    /// Deepest element nesting of one file. Allowed: 2 ..= 4,096 (the checker recurses per level).
    pub max_depth: usize,
    /// Most files read for one load, the main file and every `<include>`. Allowed: 1 ..= 65,536.
    pub max_files: usize,
}

impl Default for LoaderSettings {
    fn default() -> Self {
        LoaderSettings {
            max_file_bytes: 8 * 1024 * 1024,
            max_attributes: 256,
            max_depth: crate::xml::dom::MAX_DEPTH,
            max_files: 256,
        }
    }
}

/// A [`LoaderSettings`] field out of its allowed range.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("loader setting `{key}` = {value} is out of range (allowed: {allowed})")]
pub struct SettingsError {
    /// The field.
    pub key: &'static str,
    /// Its value.
    pub value: u64,
    /// The allowed range.
    pub allowed: &'static str,
}

impl LoaderSettings {
    /// Checks every field against its documented range.
    pub fn validate(&self) -> Result<(), SettingsError> {
        let check = |key, value: u64, lo: u64, hi: u64, allowed| {
            if (lo..=hi).contains(&value) {
                Ok(())
            } else {
                Err(SettingsError { key, value, allowed })
            }
        };
        check("max_file_bytes", self.max_file_bytes, 1, 1 << 30, "1 ..= 1073741824")?;
        check("max_attributes", self.max_attributes as u64, 1, 65_536, "1 ..= 65536")?;
        check("max_depth", self.max_depth as u64, 2, 4096, "2 ..= 4096")?;
        check("max_files", self.max_files as u64, 1, 65_536, "1 ..= 65536")
    }
}

/// One `<BehaviorTree>`.
#[derive(Debug, Clone)]
pub struct TreeDef {
    /// Its ID.
    pub id: String,
    /// The `<BehaviorTree>` element.
    pub element: Element,
}

/// Everything read from a set of files, before instantiation.
#[derive(Debug, Clone, Default)]
pub struct Project {
    /// Source files (index = `Element::file`).
    pub files: Vec<SourceFile>,
    /// The trees, in file order.
    pub trees: Vec<TreeDef>,
    /// `main_tree_to_execute` of the first file.
    pub main_tree: Option<String>,
    /// Models declared in `<TreeNodesModel>` sections (nodes and SubTrees).
    pub declared_models: Vec<NodeModel>,
    /// Errors and warnings so far.
    pub diagnostics: Vec<Diagnostic>,
    /// Trees already fully checked (type check included) by [`crate::Factory::load_file`] /
    /// `load_str`, so `create_tree` does not check them twice.
    pub checked_roots: Vec<String>,
    /// The limits this project was read with.
    pub settings: LoaderSettings,
    /// Every static check passed (set by [`crate::Factory::load_file`] / `load_str`): building
    /// a tree of it only needs the type check, which the build walk does itself.
    pub statically_checked: bool,
}

/// v3 element names and their v4 equivalents (BT.CPP's migration guide / Nav2 Humble trees).
const V3_ALIASES: &[(&str, &str)] = &[
    ("SequenceStar", "SequenceWithMemory"),
    ("FallbackStar", "Fallback"),
    ("RetryUntilSuccesful", "RetryUntilSuccessful"),
    ("SubTreePlus", "SubTree"),
    ("ReactiveFallbackStar", "ReactiveFallback"),
];

impl Project {
    /// Loads `path` and its includes with the default [`LoaderSettings`]. Problems are in
    /// [`Project::diagnostics`].
    pub fn load_file(path: &Path) -> Project {
        Self::load_file_with(path, &LoaderSettings::default())
    }

    /// Loads `path` and its includes within `settings`.
    pub fn load_file_with(path: &Path, settings: &LoaderSettings) -> Project {
        let mut p = Project {
            settings: *settings,
            ..Project::default()
        };
        let mut seen = HashSet::new();
        p.add_file(path, &mut seen, true, None);
        p
    }

    /// Loads XML text with the default [`LoaderSettings`].
    pub fn load_str(text: &str, display: &str) -> Project {
        Self::load_str_with(text, display, &LoaderSettings::default())
    }

    /// Loads XML text within `settings`.
    pub fn load_str_with(text: &str, display: &str, settings: &LoaderSettings) -> Project {
        let mut p = Project {
            settings: *settings,
            ..Project::default()
        };
        if text.len() as u64 > settings.max_file_bytes {
            p.diagnostics.push(Diagnostic {
                file: display.to_string(),
                line: 1,
                column: 1,
                message: format!(
                    "the XML text is {} bytes, more than the {}-byte limit (LoaderSettings::max_file_bytes)",
                    text.len(),
                    settings.max_file_bytes
                ),
                severity: Severity::Error,
            });
            return p;
        }
        let mut seen = HashSet::new();
        let base = std::env::current_dir().ok();
        p.add_text(text.to_string(), display.to_string(), None, base, &mut seen, true);
        p
    }

    /// Any error among the diagnostics.
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(|d| d.severity == Severity::Error)
    }

    /// The errors.
    pub fn errors(&self) -> Vec<Diagnostic> {
        self.diagnostics
            .iter()
            .filter(|d| d.severity == Severity::Error)
            .cloned()
            .collect()
    }

    /// The warnings.
    pub fn warnings(&self) -> Vec<Diagnostic> {
        self.diagnostics
            .iter()
            .filter(|d| d.severity == Severity::Warning)
            .cloned()
            .collect()
    }

    /// The tree `id`.
    pub fn tree(&self, id: &str) -> Option<&TreeDef> {
        self.trees.iter().find(|t| t.id == id)
    }

    /// The model declared for SubTree `id` in a `<TreeNodesModel>`.
    pub fn subtree_model(&self, id: &str) -> Option<&NodeModel> {
        self.declared_models
            .iter()
            .find(|m| m.kind == NodeKind::SubTree && m.id == id)
    }

    /// A located diagnostic.
    pub fn diag(&self, file: usize, offset: usize, severity: Severity, message: impl Into<String>) -> Diagnostic {
        let (display, (line, column)) = match self.files.get(file) {
            Some(f) => (f.display.clone(), f.line_col(offset)),
            None => ("<unknown>".to_string(), (1, 1)),
        };
        Diagnostic {
            file: display,
            line,
            column,
            message: message.into(),
            severity,
        }
    }

    /// A located error.
    pub fn error(&self, file: usize, offset: usize, message: impl Into<String>) -> Diagnostic {
        self.diag(file, offset, Severity::Error, message)
    }

    /// `file:line:column` of a position.
    pub fn location(&self, file: usize, offset: usize) -> String {
        let d = self.diag(file, offset, Severity::Error, "");
        format!("{}:{}:{}", d.file, d.line, d.column)
    }

    /// Reads a tree file within the limits: regular files only (checked before opening, so a FIFO
    /// cannot block), at most `max_file_bytes` (checked on the size and again while reading).
    fn read_bounded(&self, path: &Path) -> Result<String, String> {
        let limit = self.settings.max_file_bytes;
        let meta = std::fs::metadata(path).map_err(|e| format!("cannot read file: {e}"))?;
        if !meta.is_file() {
            let what = if meta.is_dir() {
                "a directory"
            } else {
                "not a regular file (a FIFO, socket or device)"
            };
            return Err(format!(
                "cannot read file: it is {what}; tree files must be regular files"
            ));
        }
        let too_big = |n: u64| {
            format!("the file is {n} bytes, more than the {limit}-byte limit (LoaderSettings::max_file_bytes)")
        };
        if meta.len() > limit {
            return Err(too_big(meta.len()));
        }
        let file = std::fs::File::open(path).map_err(|e| format!("cannot read file: {e}"))?;
        let mut bytes = Vec::with_capacity(usize::try_from(meta.len()).unwrap_or(0));
        file.take(limit + 1)
            .read_to_end(&mut bytes)
            .map_err(|e| format!("cannot read file: {e}"))?;
        if bytes.len() as u64 > limit {
            return Err(too_big(bytes.len() as u64));
        }
        String::from_utf8(bytes).map_err(|e| format!("cannot read file: it is not UTF-8 text ({e})"))
    }

    fn add_file(&mut self, path: &Path, seen: &mut HashSet<PathBuf>, first: bool, from: Option<(usize, usize)>) {
        let display = path.display().to_string();
        if self.files.len() >= self.settings.max_files {
            let msg = format!(
                "cannot include `{display}`: more than {} files in one load (LoaderSettings::max_files)",
                self.settings.max_files
            );
            if let Some((f, o)) = from {
                let d = self.error(f, o, msg);
                self.diagnostics.push(d);
            }
            return;
        }
        let canonical = path.canonicalize().unwrap_or_else(|_| path.to_path_buf());
        match self.read_bounded(path) {
            Ok(text) => {
                let base = canonical.parent().map(Path::to_path_buf);
                if !seen.insert(canonical.clone()) {
                    if let Some((f, o)) = from {
                        let d = self.error(f, o, format!("`{display}` is included more than once (include cycle?)"));
                        self.diagnostics.push(d);
                    }
                    return;
                }
                self.add_text(text, display, Some(canonical), base, seen, first);
            }
            Err(e) => {
                let d = match from {
                    Some((f, o)) => self.error(f, o, format!("cannot read included file `{display}`: {e}")),
                    None => Diagnostic {
                        file: display,
                        line: 1,
                        column: 1,
                        message: e,
                        severity: Severity::Error,
                    },
                };
                self.diagnostics.push(d);
            }
        }
    }

    fn add_text(
        &mut self,
        text: String,
        display: String,
        path: Option<PathBuf>,
        base: Option<PathBuf>,
        seen: &mut HashSet<PathBuf>,
        first: bool,
    ) {
        let file = self.files.len();
        self.files.push(SourceFile::new(display, path, text));
        let limits = dom::Limits {
            max_attributes: self.settings.max_attributes,
            max_depth: self.settings.max_depth,
        };
        let parsed = dom::parse_with(&self.files[file].text, file, &limits);
        let mut root = match parsed {
            Ok(r) => r,
            Err(e) => {
                let d = self.error(file, e.offset, e.message);
                self.diagnostics.push(d);
                return;
            }
        };
        if root.name != "root" {
            let d = self.error(
                file,
                root.offset,
                format!("the root element must be <root>, found <{}>", root.name),
            );
            self.diagnostics.push(d);
            return;
        }
        match root.attr("BTCPP_format") {
            Some("4") => {}
            other => {
                let what = match other {
                    None => "no BTCPP_format attribute".to_string(),
                    Some(v) => format!("BTCPP_format=\"{v}\""),
                };
                let d = self.diag(
                    file,
                    root.offset,
                    Severity::Warning,
                    format!("{what}: loading as a BehaviorTree.CPP v3 file (v3 names are mapped to v4); add BTCPP_format=\"4\""),
                );
                self.diagnostics.push(d);
                for child in &mut root.children {
                    if child.name == "BehaviorTree" {
                        let mut warns = Vec::new();
                        migrate_v3(child, &mut warns);
                        for (off, msg) in warns {
                            let d = self.diag(file, off, Severity::Warning, msg);
                            self.diagnostics.push(d);
                        }
                    }
                }
            }
        }
        if first {
            self.main_tree = root.attr("main_tree_to_execute").map(str::to_string);
        }
        let children = std::mem::take(&mut root.children);
        let tree_count = children.iter().filter(|c| c.name == "BehaviorTree").count();
        for child in children {
            match child.name.as_str() {
                "include" => {
                    let Some(p) = child.attr("path") else {
                        let d = self.error(file, child.offset, "<include> needs a `path` attribute");
                        self.diagnostics.push(d);
                        continue;
                    };
                    if child.attr("ros_pkg").is_some() {
                        let d = self.error(file, child.offset, "<include ros_pkg=...> needs ROS package lookup, which bt_runtime does not do; use a relative path");
                        self.diagnostics.push(d);
                        continue;
                    }
                    let rel = PathBuf::from(p);
                    let full = if rel.is_absolute() {
                        rel
                    } else {
                        base.clone().unwrap_or_default().join(rel)
                    };
                    self.add_file(&full, seen, false, Some((file, child.offset)));
                }
                "BehaviorTree" => {
                    let id = match child.attr("ID") {
                        Some(id) => id.to_string(),
                        None if tree_count == 1 => "MainTree".to_string(),
                        None => {
                            let d = self.error(
                                file,
                                child.offset,
                                "<BehaviorTree> needs an ID when a file has several trees",
                            );
                            self.diagnostics.push(d);
                            continue;
                        }
                    };
                    if let Some(prev) = self.tree(&id) {
                        let at = self.location(prev.element.file, prev.element.offset);
                        let d = self.error(
                            file,
                            child.offset,
                            format!("BehaviorTree `{id}` is defined twice (first at {at})"),
                        );
                        self.diagnostics.push(d);
                        continue;
                    }
                    self.trees.push(TreeDef { id, element: child });
                }
                "TreeNodesModel" => {
                    for m in &child.children {
                        match NodeModel::from_element(m) {
                            Ok(model) => self.declared_models.push(model),
                            Err(msg) => {
                                let d = self.error(file, m.offset, msg);
                                self.diagnostics.push(d);
                            }
                        }
                    }
                }
                other => {
                    let d = self.error(
                        file,
                        child.offset,
                        format!(
                            "unexpected <{other}> in <root> (expected <BehaviorTree>, <include> or <TreeNodesModel>)"
                        ),
                    );
                    self.diagnostics.push(d);
                }
            }
        }
    }
}

/// Rewrites v3 names into v4 ones, collecting a warning per rewrite.
fn migrate_v3(el: &mut Element, warns: &mut Vec<(usize, String)>) {
    let explicit = matches!(
        el.name.as_str(),
        "Action" | "Condition" | "Control" | "Decorator" | "SubTree" | "SubTreePlus"
    );
    for (old, new) in V3_ALIASES {
        if el.name == *old {
            warns.push((
                el.offset,
                format!("`{old}` is a BehaviorTree.CPP v3 name; loaded as `{new}`"),
            ));
            el.name = new.to_string();
            if *old == "SubTreePlus" {
                // v3 SubTreePlus already remapped with `{}`; only `__autoremap` changes.
                for a in &mut el.attrs {
                    if a.name == "__autoremap" {
                        a.name = "_autoremap".into();
                    }
                }
                for c in &mut el.children {
                    migrate_v3(c, warns);
                }
                return;
            }
        }
    }
    if explicit {
        if let Some(a) = el.attrs.iter_mut().find(|a| a.name == "ID") {
            for (old, new) in V3_ALIASES {
                if a.value == *old {
                    warns.push((
                        a.offset,
                        format!("`{old}` is a BehaviorTree.CPP v3 name; loaded as `{new}`"),
                    ));
                    a.value = new.to_string();
                }
            }
        }
    }
    if el.name == "SubTree" {
        // v3 <SubTree>: `__shared_blackboard="true"` shares everything; other attributes remap
        // `internal="external"` without braces.
        for a in &mut el.attrs {
            if a.name == "__shared_blackboard" {
                a.name = "_autoremap".into();
            } else if a.name != "ID" && a.name != "name" && !a.name.starts_with('_') && !a.value.starts_with('{') {
                a.value = format!("{{{}}}", a.value);
            }
        }
    }
    let is_parallel = el.name == "Parallel" || (el.name == "Control" && el.attr("ID") == Some("Parallel"));
    if is_parallel {
        for a in &mut el.attrs {
            let new = match a.name.as_str() {
                "success_threshold" => "success_count",
                "failure_threshold" => "failure_count",
                _ => continue,
            };
            warns.push((a.offset, format!("v3 port `{}` of Parallel loaded as `{new}`", a.name)));
            a.name = new.into();
        }
    }
    for c in &mut el.children {
        migrate_v3(c, warns);
    }
}
