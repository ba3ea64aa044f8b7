//! `omninav sim`: the NMPC in closed loop on a scenario, offline.

/// Arguments of `omninav sim`.
#[derive(clap::Args)]
pub struct SimArgs {
    /// Scenario file (the schema of `scenarios/README.md`).
    #[arg(long)]
    pub scenario: std::path::PathBuf,
}

/// Runs the subcommand; returns the process exit code.
pub fn run(_args: SimArgs) -> anyhow::Result<u8> {
    anyhow::bail!("not built yet")
}
