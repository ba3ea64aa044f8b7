//! The factory (BT.CPP's `BehaviorTreeFactory`): the registry of node types with their models,
//! user enums and the clock; loads, checks and instantiates trees.

use std::collections::{BTreeMap, HashMap};
use std::path::Path;
use std::sync::Arc;

use crate::action::{AsyncAction, FnNode, FutureAction, Stateful, StatefulAction};
use crate::clock::{system_clock, Clock};
use crate::error::{Diagnostic, LoadError, Severity, TickError};
use crate::model::{tree_nodes_model_xml, NodeModel};
use crate::ports::PortSpec;
use crate::status::{NodeKind, NodeStatus};
use crate::tree::{TickContext, Tree, TreeNode};
use crate::xml::loader::{LoaderSettings, Project, SettingsError};

/// What a builder gets to construct one node instance.
#[derive(Debug)]
pub struct BuildInfo<'a> {
    /// Instance name.
    pub name: &'a str,
    /// Registration ID.
    pub id: &'a str,
    /// Full path.
    pub path: &'a str,
    /// XML attributes as written.
    pub attributes: &'a [(String, String)],
}

impl BuildInfo<'_> {
    /// The raw XML value of attribute `name` (port literal or `{key}`).
    pub fn attribute(&self, name: &str) -> Option<&str> {
        self.attributes.iter().find(|(k, _)| k == name).map(|(_, v)| v.as_str())
    }
}

/// Creates one node instance.
pub type Builder = Arc<dyn Fn(&BuildInfo<'_>) -> Result<Box<dyn TreeNode>, String> + Send + Sync>;

/// One registered node type.
pub(crate) struct Registration {
    pub model: NodeModel,
    pub builder: Builder,
    pub sync_leaf: bool,
}

/// The registry of node types.
pub struct Factory {
    pub(crate) regs: BTreeMap<String, Registration>,
    pub(crate) enums: HashMap<String, i64>,
    pub(crate) clock: Arc<dyn Clock>,
    pub(crate) loader: LoaderSettings,
    pub(crate) tree_settings: crate::tree::TreeSettings,
}

impl Default for Factory {
    fn default() -> Self {
        Self::new()
    }
}

impl std::fmt::Debug for Factory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Factory")
            .field("nodes", &self.regs.keys().collect::<Vec<_>>())
            .finish()
    }
}

impl Factory {
    /// A factory with the built-in catalogue (BT.CPP 4 and Nav2's generic nodes).
    pub fn new() -> Self {
        let mut f = Self::empty();
        crate::nodes::register_builtins(&mut f);
        f
    }

    /// A factory with no nodes at all.
    pub fn empty() -> Self {
        Factory {
            regs: BTreeMap::new(),
            enums: HashMap::new(),
            clock: system_clock(),
            loader: LoaderSettings::default(),
            tree_settings: crate::tree::TreeSettings::default(),
        }
    }

    /// Uses `clock` for the trees created from now on (a [`crate::ManualClock`] in tests).
    pub fn set_clock(&mut self, clock: Arc<dyn Clock>) {
        self.clock = clock;
    }

    /// Sets the limits on what loading reads (file size, attributes, nesting, included files).
    pub fn set_loader_settings(&mut self, settings: LoaderSettings) -> Result<(), SettingsError> {
        settings.validate()?;
        self.loader = settings;
        Ok(())
    }

    /// Run-time settings given to the trees created from now on.
    pub fn set_tree_settings(&mut self, settings: crate::tree::TreeSettings) {
        self.tree_settings = settings;
    }

    /// The loader's limits.
    pub fn loader_settings(&self) -> &LoaderSettings {
        &self.loader
    }

    /// The clock.
    pub fn clock(&self) -> &Arc<dyn Clock> {
        &self.clock
    }

    /// Registers a node type with a full model and a builder (the general form).
    pub fn register_model(
        &mut self,
        model: NodeModel,
        builder: impl Fn(&BuildInfo<'_>) -> Result<Box<dyn TreeNode>, String> + Send + Sync + 'static,
    ) {
        let sync_leaf = false;
        self.regs.insert(
            model.id.clone(),
            Registration {
                model,
                builder: Arc::new(builder),
                sync_leaf,
            },
        );
    }

    /// Registers a node type of `kind` with static ports and a builder.
    pub fn register_node(
        &mut self,
        id: &str,
        kind: NodeKind,
        ports: &[PortSpec],
        builder: impl Fn(&BuildInfo<'_>) -> Result<Box<dyn TreeNode>, String> + Send + Sync + 'static,
    ) {
        self.register_model(NodeModel::from_specs(id, kind, ports), builder);
    }

    /// Registers a synchronous action (BT.CPP's `registerSimpleAction`): the closure is cloned for
    /// every instance and must not return RUNNING.
    pub fn register_sync_action<F>(&mut self, id: &str, ports: &[PortSpec], f: F)
    where
        F: FnMut(&mut TickContext<'_>) -> Result<NodeStatus, TickError> + Clone + Send + Sync + 'static,
    {
        self.register_leaf(id, NodeKind::Action, ports, f);
    }

    /// Registers a condition (BT.CPP's `registerSimpleCondition`).
    pub fn register_condition<F>(&mut self, id: &str, ports: &[PortSpec], f: F)
    where
        F: FnMut(&mut TickContext<'_>) -> Result<NodeStatus, TickError> + Clone + Send + Sync + 'static,
    {
        self.register_leaf(id, NodeKind::Condition, ports, f);
    }

    fn register_leaf<F>(&mut self, id: &str, kind: NodeKind, ports: &[PortSpec], f: F)
    where
        F: FnMut(&mut TickContext<'_>) -> Result<NodeStatus, TickError> + Clone + Send + Sync + 'static,
    {
        let model = NodeModel::from_specs(id, kind, ports);
        let builder: Builder = Arc::new(move |_: &BuildInfo<'_>| Ok(Box::new(FnNode(f.clone())) as Box<dyn TreeNode>));
        self.regs.insert(
            id.to_string(),
            Registration {
                model,
                builder,
                sync_leaf: true,
            },
        );
    }

    /// Registers a stateful action (on_start / on_running / on_halted); `make` builds one instance.
    pub fn register_stateful_action<A, M>(&mut self, id: &str, ports: &[PortSpec], make: M)
    where
        A: StatefulAction + 'static,
        M: Fn() -> A + Send + Sync + 'static,
    {
        self.register_node(id, NodeKind::Action, ports, move |_| Ok(Box::new(Stateful(make()))));
    }

    /// Registers an action whose work is a future, polled once per tick.
    pub fn register_async_action<A, M>(&mut self, id: &str, ports: &[PortSpec], make: M)
    where
        A: AsyncAction + 'static,
        M: Fn() -> A + Send + Sync + 'static,
    {
        self.register_node(id, NodeKind::Action, ports, move |_| {
            Ok(Box::new(Stateful(FutureAction::new(make()))))
        });
    }

    /// Registers a scripting enum value (BT.CPP's `registerScriptingEnum`): `RED` in scripts and in
    /// `Switch` cases reads as `value`.
    pub fn register_enum(&mut self, name: &str, value: i64) {
        self.enums.insert(name.to_string(), value);
    }

    /// Registers several enum values.
    pub fn register_enums(&mut self, values: &[(&str, i64)]) {
        for (n, v) in values {
            self.register_enum(n, *v);
        }
    }

    /// Removes a registration.
    pub fn unregister(&mut self, id: &str) -> bool {
        self.regs.remove(id).is_some()
    }

    /// The model of `id`.
    pub fn model(&self, id: &str) -> Option<&NodeModel> {
        self.regs.get(id).map(|r| &r.model)
    }

    /// All models, sorted by ID.
    pub fn models(&self) -> impl Iterator<Item = &NodeModel> {
        self.regs.values().map(|r| &r.model)
    }

    /// The registry's `<TreeNodesModel>` XML (for Groot2); built-ins included when asked.
    pub fn tree_nodes_model_xml(&self, include_builtins: bool) -> String {
        tree_nodes_model_xml(self.models().filter(|m| include_builtins || !m.builtin))
    }

    /// The registrations' models, borrowed.
    pub(crate) fn models_view(&self) -> crate::model::Models<'_> {
        crate::model::Models {
            regs: &self.regs,
            extra: None,
        }
    }

    /// Loads a file (and its includes) and checks everything in it; `Err` holds every error.
    pub fn load_file(&self, path: impl AsRef<Path>) -> Result<Project, LoadError> {
        let project = Project::load_file_with(path.as_ref(), &self.loader);
        self.finish_load(project, true)
    }

    /// Loads XML text (`display` names it in diagnostics; includes resolve against the working dir).
    pub fn load_str(&self, xml: &str, display: &str) -> Result<Project, LoadError> {
        let project = Project::load_str_with(xml, display, &self.loader);
        self.finish_load(project, true)
    }

    /// Checks a loaded project: every static check, then the blackboard type check of the trees
    /// to run (`type_check`; skipped when a tree is built right after, since building does the
    /// same walk).
    fn finish_load(&self, mut project: Project, type_check: bool) -> Result<Project, LoadError> {
        let diags = crate::xml::check::check_all(&project, self.models_view(), None, type_check);
        project.diagnostics.extend(diags);
        if project.has_errors() {
            return Err(LoadError {
                errors: project.errors(),
            });
        }
        project.statically_checked = true;
        if type_check {
            project.checked_roots = crate::xml::build::roots_to_check(&project, None);
        }
        Ok(project)
    }

    /// Checks files against the registry plus `extra_models` (a Groot2-style `<TreeNodesModel>`
    /// file: nodes known only by their model). Returns all diagnostics (errors and warnings).
    pub fn check_files(&self, files: &[&Path], extra_models: Option<&Path>) -> Vec<Diagnostic> {
        let mut models: BTreeMap<String, NodeModel> = BTreeMap::new();
        let mut out = Vec::new();
        if let Some(model_path) = extra_models {
            let mp = Project::load_file_with(model_path, &self.loader);
            out.extend(mp.diagnostics.iter().cloned());
            for m in &mp.declared_models {
                models.entry(m.id.clone()).or_insert_with(|| m.clone());
            }
        }
        for f in files {
            let project = Project::load_file_with(f, &self.loader);
            let mut diags = project.diagnostics.clone();
            // Nodes declared in the file's own <TreeNodesModel> are known too (as in Groot2).
            let mut file_models = models.clone();
            for m in project.declared_models.iter().filter(|m| m.kind != NodeKind::SubTree) {
                file_models.entry(m.id.clone()).or_insert_with(|| m.clone());
            }
            let view = crate::model::Models {
                regs: &self.regs,
                extra: Some(&file_models),
            };
            diags.extend(crate::xml::check::check_all(&project, view, None, true));
            out.extend(diags);
        }
        out
    }

    /// Instantiates tree `tree_id` (default: `main_tree_to_execute`, or the only tree).
    pub fn create_tree(&self, project: &Project, tree_id: Option<&str>) -> Result<Tree, LoadError> {
        crate::xml::build::instantiate(self, project, tree_id)
    }

    /// [`Factory::load_file`] then [`Factory::create_tree`].
    pub fn create_tree_from_file(&self, path: impl AsRef<Path>, tree_id: Option<&str>) -> Result<Tree, LoadError> {
        let p = Project::load_file_with(path.as_ref(), &self.loader);
        let p = self.finish_load(p, false)?;
        self.create_tree(&p, tree_id)
    }

    /// [`Factory::load_str`] then [`Factory::create_tree`] (the blackboard type check is done
    /// once, by the build).
    pub fn create_tree_from_text(&self, xml: &str, tree_id: Option<&str>) -> Result<Tree, LoadError> {
        let p = Project::load_str_with(xml, "<string>", &self.loader);
        let p = self.finish_load(p, false)?;
        self.create_tree(&p, tree_id)
    }
}

/// Only errors of a diagnostic list.
pub fn errors_only(diags: &[Diagnostic]) -> Vec<Diagnostic> {
    diags
        .iter()
        .filter(|d| d.severity == Severity::Error)
        .cloned()
        .collect()
}
