//! `tree_nodes_model` binary: writes the `<TreeNodesModel>` of our BT node library (IDs, kinds,
//! ports with types, defaults and descriptions) so Groot2 can open and edit the shipped trees:
//! `ros2 run behavior_trees tree_nodes_model -o omninav_nodes.xml`, then load that file in
//! Groot2's node palette. `--with-builtins` adds the BT.CPP built-in nodes.

use std::process::ExitCode;

const USAGE: &str = "usage: tree_nodes_model [--with-builtins] [-o FILE]\n\
  Prints (or writes to FILE) the TreeNodesModel XML of the omninav BT node library for Groot2.";

fn main() -> ExitCode {
    let mut builtins = false;
    let mut output: Option<String> = None;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--with-builtins" => builtins = true,
            "-o" | "--output" => match args.next() {
                Some(path) => output = Some(path),
                None => {
                    eprintln!("tree_nodes_model: {arg} needs a file name\n{USAGE}");
                    return ExitCode::from(2);
                }
            },
            "-h" | "--help" => {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            // `ros2 run` users may add ROS arguments; this tool has none.
            "--ros-args" => break,
            other => {
                eprintln!("tree_nodes_model: unknown argument `{other}`\n{USAGE}");
                return ExitCode::from(2);
            }
        }
    }
    let xml = behavior_trees::tree_nodes_model_xml(builtins);
    match output {
        None => {
            print!("{xml}");
            ExitCode::SUCCESS
        }
        Some(path) => match std::fs::write(&path, xml) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("tree_nodes_model: writing {path}: {e}");
                ExitCode::from(1)
            }
        },
    }
}
