//! `omninav bt`: check, list and run behavior trees. `check` and `nodes` know bt_navigator's
//! node library (ours and Nav2's catalogue, `behavior_trees`) besides the built-in nodes; `run`
//! ticks trees of built-in nodes only (our nodes need the navigator's servers).

use std::path::PathBuf;

use bt_runtime::{Factory, NodeStatus, Severity};

/// Arguments of `omninav bt`.
#[derive(clap::Args)]
pub struct BtArgs {
    #[command(subcommand)]
    pub command: BtCommand,
}

/// The `omninav bt` subcommands.
#[derive(clap::Subcommand)]
pub enum BtCommand {
    /// Load and check tree files against bt_navigator's node library; print every error as
    /// `file:line:column: message`.
    Check {
        /// Tree files (BT.CPP 4 or 3 XML).
        #[arg(required = true)]
        files: Vec<PathBuf>,
        /// A `<TreeNodesModel>` file describing nodes that are not built in (e.g. Nav2's).
        #[arg(long)]
        model: Option<PathBuf>,
    },
    /// Print the TreeNodesModel XML of bt_navigator's node library (built-in nodes included).
    Nodes,
    /// Build a tree with the built-in nodes and tick it until it is not RUNNING; print JSON.
    Run {
        /// Tree file.
        file: PathBuf,
        /// BehaviorTree ID to run (default: main_tree_to_execute, or the only tree).
        #[arg(long)]
        tree: Option<String>,
        /// Most ticks before giving up, >= 1.
        #[arg(long, default_value_t = 50, value_parser = clap::value_parser!(u32).range(1..))]
        max_ticks: u32,
    },
}

/// Runs the subcommand; returns the process exit code.
pub fn run(args: BtArgs) -> anyhow::Result<u8> {
    match args.command {
        BtCommand::Check { files, model } => Ok(check(&files, model.as_deref())),
        BtCommand::Nodes => {
            print!("{}", navigator_factory().tree_nodes_model_xml(true));
            Ok(0)
        }
        BtCommand::Run { file, tree, max_ticks } => {
            let (json, code) = run_tree(&file, tree.as_deref(), max_ticks as usize);
            println!("{json}");
            Ok(code)
        }
    }
}

/// The factory bt_navigator builds its trees with, without a ROS link (enough to check trees).
fn navigator_factory() -> Factory {
    behavior_trees::factory(&behavior_trees::NavContext::offline())
}

fn check(files: &[PathBuf], model: Option<&std::path::Path>) -> u8 {
    let factory = navigator_factory();
    let paths: Vec<&std::path::Path> = files.iter().map(PathBuf::as_path).collect();
    let diags = factory.check_files(&paths, model);
    let mut errors = 0;
    for d in &diags {
        match d.severity {
            Severity::Error => {
                errors += 1;
                println!("{d}");
            }
            Severity::Warning => eprintln!("{d}"),
        }
    }
    u8::from(errors > 0)
}

fn error_json(message: &str) -> String {
    format!(
        "{{\"status\": \"ERROR\", \"error\": {}}}",
        serde_json::Value::String(message.to_string())
    )
}

/// Builds and runs the tree; returns the JSON line and the exit code.
pub fn run_tree(file: &std::path::Path, tree: Option<&str>, max_ticks: usize) -> (String, u8) {
    let factory = Factory::new();
    let project = match factory.load_file(file) {
        Ok(p) => p,
        Err(e) => return (error_json(&e.to_string()), 1),
    };
    for w in project.warnings() {
        eprintln!("{w}");
    }
    let mut t = match factory.create_tree(&project, tree) {
        Ok(t) => t,
        Err(e) => return (error_json(&e.to_string()), 1),
    };
    let mut ticks: Vec<&'static str> = Vec::new();
    let mut status = NodeStatus::Idle;
    for _ in 0..max_ticks {
        match t.tick_once() {
            Ok(s) => {
                status = s;
                ticks.push(s.as_str());
                if s != NodeStatus::Running {
                    break;
                }
            }
            Err(e) => return (error_json(&e.to_string()), 1),
        }
    }
    let status_text = if ticks.is_empty() { "IDLE" } else { status.as_str() };
    let mut bb = serde_json::Map::new();
    for (k, v) in t.blackboard().text_entries(0) {
        bb.insert(k, serde_json::Value::String(v));
    }
    let json = format!(
        "{{\"status\": {}, \"ticks\": {}, \"blackboard\": {}}}",
        serde_json::Value::String(status_text.to_string()),
        serde_json::to_string(&ticks).unwrap_or_else(|_| "[]".into()),
        serde_json::Value::Object(bb)
    );
    (json, 0)
}
