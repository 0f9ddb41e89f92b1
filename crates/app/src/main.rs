//! `toonvk`: render OBJ models as cartoons and technical illustrations, on any Vulkan
//! device including lavapipe (no GPU, no display).

mod bench_cmd;
mod camera_args;
mod cli;
mod conformance;
mod devices_cmd;
mod diff_cmd;
mod explain_cmd;
mod frame_capture;
mod output_plan;
mod parse;
mod pipeline_cache;
#[allow(unsafe_code)] // the counting allocator and mallopt: see process/mod.rs
mod process;
mod render_cmd;
mod scene_args;
mod twin;
mod usage;
mod viewer;

use std::process::ExitCode;

use clap::Parser;

#[global_allocator]
static HEAP: process::heap::Counting = process::heap::Counting;

fn main() -> ExitCode {
    process::malloc_trim::keep_freed_memory();
    let cli = cli::Cli::parse();
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or(cli.log_level()))
        .format_timestamp(None)
        .init();
    let validate = cli.validate || cli::validation_requested();
    if let Some(scene) = cli.command.as_ref().and_then(cli::Command::scene_args) {
        scene.apply_read_limits();
    }
    let result = match &cli.command {
        Some(cli::Command::Render(args)) => render_cmd::run(args, validate),
        Some(cli::Command::Devices(args)) => devices_cmd::run(args, validate),
        Some(cli::Command::Passes(args)) => explain_cmd::passes(args, validate),
        Some(cli::Command::Explain(args)) => explain_cmd::run(args, validate),
        Some(cli::Command::Sheet(args)) => render_cmd::sheet(args, validate),
        Some(cli::Command::Style(args)) => render_cmd::print_style(args),
        Some(cli::Command::View(args)) => viewer::run(args.clone(), validate),
        Some(cli::Command::Bench(args)) => bench_cmd::run(args, validate),
        Some(cli::Command::Diff(args)) => diff_cmd::run(args),
        Some(cli::Command::Twin(args)) => twin::run(args, validate),
        Some(cli::Command::Conformance(args)) => conformance::run(args, validate),
        Some(cli::Command::Completions { shell }) => {
            use clap::CommandFactory;
            clap_complete::generate(
                *shell,
                &mut cli::Cli::command(),
                "toonvk",
                &mut std::io::stdout(),
            );
            Ok(Vec::new())
        }
        Some(cli::Command::Man) => {
            use clap::CommandFactory;
            clap_mangen::Man::new(cli::Cli::command())
                .render(&mut std::io::stdout())
                .map(|_| Vec::new())
                .map_err(anyhow::Error::from)
        }
        None => render_cmd::run(&cli::RenderArgs::default_args(), validate),
    };
    match result {
        Ok(messages) if messages.is_empty() => ExitCode::SUCCESS,
        Ok(messages) => {
            eprintln!(
                "error: the validation layer reported {} message(s):",
                messages.len()
            );
            for m in &messages {
                eprintln!("  {m}");
            }
            ExitCode::from(3)
        }
        Err(e) if e.downcast_ref::<usage::Exit>().is_some() => {
            ExitCode::from(e.downcast_ref::<usage::Exit>().map(|x| x.0).unwrap_or(1))
        }
        Err(e) if e.downcast_ref::<usage::Usage>().is_some() => {
            eprintln!("error: {e:#}\n\nFor more information, try '--help'.");
            ExitCode::from(2)
        }
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
