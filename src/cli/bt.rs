//! `omninav bt`: check, list and run behavior trees with the built-in nodes.

/// Arguments of `omninav bt`.
#[derive(clap::Args)]
pub struct BtArgs {
    /// Tree files.
    pub files: Vec<std::path::PathBuf>,
}

/// Runs the subcommand; returns the process exit code.
pub fn run(_args: BtArgs) -> anyhow::Result<u8> {
    anyhow::bail!("not built yet")
}
