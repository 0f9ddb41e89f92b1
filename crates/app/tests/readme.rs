//! The README stays true: every `toonvk` command of its usage block names a subcommand and
//! options that exist, every option of its table is one `toonvk render` takes, and the
//! commands that need no files of their own run.

mod common;

use std::collections::BTreeSet;

use common::{ok, temp_dir};

fn readme() -> String {
    std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../README.md"),
    )
    .expect("README.md")
}

fn help(args: &[&str]) -> String {
    let mut a = args.to_vec();
    a.push("--help");
    let o = ok(&temp_dir("readme-help"), &a);
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// The options (`--name`, `-o`) in `text`.
fn options(text: &str) -> BTreeSet<String> {
    text.split(|c: char| c.is_whitespace() || c == '`' || c == ',' || c == '|' || c == '=')
        .filter(|t| t.starts_with('-') && t.len() > 1 && t != &"-")
        .filter(|t| {
            t[1..]
                .chars()
                .next()
                .is_some_and(|c| c == '-' || c.is_ascii_alphabetic())
        })
        .map(|t| {
            t.trim_end_matches(|c: char| !c.is_ascii_alphanumeric())
                .to_owned()
        })
        .collect()
}

#[test]
fn every_readme_command_names_what_exists() {
    let text = readme();
    let usage = text
        .split("## Using it")
        .nth(1)
        .and_then(|s| s.split("```sh").nth(1))
        .and_then(|s| s.split("```").next())
        .expect("the usage block");
    let global = help(&[]);
    let mut checked = 0;
    for line in usage.lines().filter(|l| l.starts_with("toonvk ")) {
        let command = line.split(" #").next().unwrap();
        // Before a pipe or a redirection: toonvk's own words.
        let command = command.split(['|', '>']).next().unwrap();
        let words: Vec<&str> = command.split_whitespace().collect();
        let sub = words[1];
        let sub_help = help(&[sub]);
        for opt in options(&words[2..].join(" ")) {
            assert!(
                sub_help.contains(&opt) || global.contains(&opt),
                "README: `{line}`: `toonvk {sub}` has no {opt}"
            );
        }
        checked += 1;
    }
    assert!(checked > 30, "{checked} commands");
}

#[test]
fn every_option_of_the_readme_table_is_one_render_takes() {
    let text = readme();
    let render = help(&["render"]);
    let table: Vec<&str> = text.lines().filter(|l| l.starts_with("| `")).collect();
    assert!(table.len() > 10, "the option table");
    for row in table {
        let first = row.split(" | ").next().unwrap();
        for opt in options(first) {
            assert!(
                render.contains(&opt),
                "README's table: `toonvk render` has no {opt}"
            );
        }
    }
}

/// The README's commands that need no file of their own, run as the README writes them
/// (each must still be in it).
#[test]
fn the_readme_commands_without_files_run() {
    let text = readme();
    let dir = temp_dir("readme-run");
    for command in [
        "toonvk render",
        "toonvk render builtin:torus:100000 --camera 0,60 --bands 3 --outline-width 8",
        "toonvk style report",
        "toonvk explain lines --style ink --format markdown",
        "toonvk explain --format html -o frame.html",
        "toonvk devices",
        "toonvk passes",
    ] {
        assert!(
            text.lines().any(|l| {
                let own = l.split(" #").next().unwrap().split(" >").next().unwrap();
                own.trim_end() == command
            }),
            "README no longer has `{command}`"
        );
        let args: Vec<&str> = command.split_whitespace().skip(1).collect();
        ok(&dir, &args);
    }
    assert!(dir.join("toon.png").is_file() && dir.join("frame.html").is_file());
}
