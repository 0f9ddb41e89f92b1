//! The options of `toonvk conformance`.

use clap::{Args, Subcommand};

/// Options of `conformance`.
#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true)]
pub struct ConformanceArgs {
    /// `compare A B`: which scenes differ between two runs.
    #[command(subcommand)]
    pub command: Option<ConformanceCommand>,

    /// A suite file (TOML) [default: conformance/default.toml, built in].
    pub suite: Option<std::path::PathBuf>,

    /// Where the reports and pictures go.
    #[arg(long, default_value = "conformance-out", value_name = "DIR")]
    pub out: std::path::PathBuf,

    /// Use the first device whose name contains NAME, or `driver:lavapipe`.
    #[arg(long, value_name = "NAME")]
    pub device: Option<String>,

    /// Write this driver's references from this run (and say what changed), instead of
    /// comparing.
    #[arg(long)]
    pub bless: bool,

    /// The references folder (one folder per driver inside) [default: conformance/references].
    #[arg(long, value_name = "DIR")]
    pub references: Option<std::path::PathBuf>,

    /// Compare with another driver's references (by default a driver is compared only with
    /// its own).
    #[arg(long, value_name = "DRIVER")]
    pub reference_driver: Option<String>,

    /// Expected failures, `NAME,Fail` lines [default: conformance/<driver>-fails.txt].
    #[arg(long, value_name = "FILE")]
    pub baseline: Option<std::path::PathBuf>,

    /// Known flakes, regular expressions [default: conformance/<driver>-flakes.txt].
    #[arg(long, value_name = "FILE")]
    pub flakes: Option<std::path::PathBuf>,

    /// Scenes not run, regular expressions [default: conformance/<driver>-skips.txt].
    #[arg(long, value_name = "FILE")]
    pub skips: Option<std::path::PathBuf>,

    /// Scenes drawn at once.
    #[arg(long, default_value_t = 1, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=64))]
    pub jobs: u64,

    /// googletest protocol (deqp-runner's gtest-runner): list the tests.
    #[arg(long = "gtest_list_tests")]
    pub gtest_list_tests: bool,

    /// googletest protocol: run the tests named `A:B:…` (`SUITE.scene`).
    #[arg(long = "gtest_filter", value_name = "NAMES")]
    pub gtest_filter: Option<String>,
}

/// What `conformance` does besides running a suite.
#[derive(Subcommand, Debug)]
pub enum ConformanceCommand {
    /// Which scenes differ between two runs (two drivers, or two versions of one): their
    /// pictures compared with FLIP, the heat maps written; exit 1 if any differ.
    Compare {
        /// The first run: its --out folder or its results.json.
        a: std::path::PathBuf,
        /// The second run.
        b: std::path::PathBuf,
        /// Where the heat maps go.
        #[arg(long, default_value = "conformance-compare", value_name = "DIR")]
        out: std::path::PathBuf,
        /// Largest FLIP mean counted as the same picture.
        #[arg(long, default_value_t = 0.0, value_name = "T")]
        threshold: f32,
    },
}
