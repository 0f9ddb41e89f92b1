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

    /// Instead of comparing: capture the scenes every measured CPU drew alike as
    /// gfxreconstruct traces in DIR, with a piglit `traces.yml` of their checksums (needs a
    /// display and gfxreconstruct; see docs/conformance.md).
    #[arg(long, value_name = "DIR", conflicts_with_all = ["bless", "gtest_filter", "gtest_list_tests"])]
    pub traces: Option<std::path::PathBuf>,

    /// A style override for every scene, after the scene's own (`KEY=VALUE`, as `render
    /// --set`): what a change would break.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,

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
    /// How far each scene strays from its reference over several runs (CPUs, lavapipe
    /// code paths): a table, and with --out the data file a suite's tolerances are
    /// checked against (conformance/spread/).
    Spread {
        /// The runs: --out folders or results.json files.
        #[arg(required_unless_present = "check")]
        runs: Vec<std::path::PathBuf>,
        /// Write the measurements here (TOML).
        #[arg(long, value_name = "FILE", conflicts_with = "check")]
        out: Option<std::path::PathBuf>,
        /// Instead: check that the suite's tolerances cover every run measured in
        /// conformance/spread/ (exit 1 naming each scene that falls short).
        #[arg(long)]
        check: bool,
        /// The suite --check reads [default: the default suite].
        #[arg(long, value_name = "FILE", requires = "check")]
        suite: Option<std::path::PathBuf>,
        /// The measurements --check reads [default: conformance/spread].
        #[arg(long, value_name = "DIR", requires = "check")]
        spread: Option<std::path::PathBuf>,
    },
}
