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
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Sim(args) => cli::sim::run(args),
        Command::Bt(args) => cli::bt::run(args),
    };
    match result {
        Ok(code) => std::process::ExitCode::from(code),
        Err(err) => {
            eprintln!("error: {err:#}");
            std::process::ExitCode::from(2)
        }
    }
}
