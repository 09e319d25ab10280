//! Subcommands, one file each; the flags they share are in `flags.rs`.
//! Each command parses its flags, calls the library and writes what it returns.

mod curves;
mod fit;
mod flags;
mod heavy_damping;
mod map;
mod progress;
mod run;
mod simulate;
mod surfaces;
mod sweep;
mod threshold;
mod touchdown;
mod validate;
mod work_precision;

use clap::{Parser, Subcommand};
use gwimpact::error::Result;

#[derive(Parser)]
#[command(
    name = "gwimpact",
    version,
    about = "Impact dynamics of a slider on an adhesive rough (Greenwood-Williamson) surface"
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the surfaces (Table 1) with their dimensionless groups
    Surfaces(surfaces::SurfacesArgs),
    /// The paper's quasi-static work curves and COR against mean separation (Figs. 3-6)
    Curves(curves::CurvesArgs),
    /// The main job: sweeps, thresholds, comparison and the paper's curves for a scenes CSV
    Run(run::RunArgs),
    /// Simulate one impact
    Simulate(simulate::SimulateArgs),
    /// COR against impact speed (parallel sweep)
    Sweep(sweep::SweepArgs),
    /// The sticking threshold: the speed below which the slider does not come back
    Threshold(threshold::ThresholdArgs),
    /// Error against run time for every integrator and tolerance
    WorkPrecision(work_precision::WorkPrecisionArgs),
    /// The sticking threshold (or one impact's COR) over a grid of two parameters, in shards if asked
    Map(map::MapArgs),
    /// Join the shards of a map (`map --shard K/N`) into the map, in canonical order
    Merge(map::MergeArgs),
    /// Touchdown and takeoff of a slider on its air bearing: the folds of its rest as the flying height falls and rises
    Touchdown(touchdown::TouchdownArgs),
    /// Fit 1 to 3 parameters to measured COR against speed: estimates, standard errors, v_c
    Fit(fit::FitArgs),
    /// Run every correctness check against its independent reference (exit 1 if one fails)
    Validate(validate::ValidateArgs),
}

/// Runs the chosen subcommand.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Surfaces(a) => surfaces::run(a),
        Command::Curves(a) => curves::run(a),
        Command::Run(a) => run::run(a),
        Command::Simulate(a) => simulate::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Threshold(a) => threshold::run(a),
        Command::WorkPrecision(a) => work_precision::run(a),
        Command::Map(a) => map::run(a),
        Command::Merge(a) => map::run_merge(a),
        Command::Touchdown(a) => touchdown::run(a),
        Command::Fit(a) => fit::run(a),
        Command::Validate(a) => validate::run(a),
    }
}
