//! `omninav`: the command-line front end (offline NMPC runs, behavior-tree tools, the demo).

mod cli;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "omninav",
    version,
    about = "ROS 2 navigation for omni-directional (mecanum) robots"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run the NMPC in closed loop on a scenario, offline (no ROS).
    Sim(cli::sim::SimArgs),
    /// Behavior-tree tools: check, list nodes, run.
    Bt(cli::bt::BtArgs),
    /// The whole stack in one process over DDS; a client navigates to the scenario's goal.
    Demo(cli::demo::DemoArgs),
    /// The whole stack in one process, serving goals from outside (a ROS 2 user) until Ctrl-C.
    Launch(cli::launch::LaunchArgs),
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Sim(args) => cli::sim::run(args),
        Command::Bt(args) => cli::bt::run(args),
        Command::Demo(args) => cli::demo::run(args),
        Command::Launch(args) => cli::launch::run(args),
    };
    match result {
        Ok(code) => std::process::ExitCode::from(code),
        Err(err) => {
            eprintln!("error: {err:#}");
            std::process::ExitCode::from(2)
        }
    }
}
