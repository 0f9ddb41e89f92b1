//! Expected results in the files Mesa's CI keeps for every driver, as deqp-runner reads
//! them: `<driver>-fails.txt` (`name,Fail` or `name,Crash` lines), `-flakes.txt` and
//! `-skips.txt` (one regular expression per line); `#` starts a comment.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{bail, Result};
use regex::RegexSet;

/// What a scene did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Status {
    /// Within the thresholds.
    Pass,
    /// Over a threshold, or no reference.
    Fail,
    /// The scene could not be drawn (an error).
    Crash,
    /// Not run (a skips entry).
    Skip,
}

/// How a result compares with the baseline.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Verdict {
    /// Passed, as expected.
    Pass,
    /// Failed and the baseline says so.
    ExpectedFail,
    /// Failed; the flakes file matches it.
    KnownFlake,
    /// Skipped by the skips file.
    Skip,
    /// Failed or crashed, not expected: fails the run.
    UnexpectedFail,
    /// Passed where the baseline expects a failure: fails the run (update the baseline).
    UnexpectedPass,
}

impl Verdict {
    /// Whether this result fails the run.
    pub fn unexpected(self) -> bool {
        matches!(self, Verdict::UnexpectedFail | Verdict::UnexpectedPass)
    }
}

/// The expected results of one driver.
#[derive(Default)]
pub struct Baseline {
    fails: BTreeMap<String, Status>,
    flakes: Option<RegexSet>,
    skips: Option<RegexSet>,
}

fn lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'))
}

/// The text of a baseline file through the one checked reader (regular files only, under
/// the size cap: a FIFO named as a baseline is refused, not waited on), or None when the
/// file is absent and `required` is false (a driver without expectations).
fn text_of(path: &Path, what: &str, required: bool) -> Result<Option<String>> {
    if !required && std::fs::symlink_metadata(path).is_err() {
        return Ok(None);
    }
    let bytes = mesh::files::read_file(path, what, mesh::files::file_limit())?;
    String::from_utf8(bytes)
        .map(Some)
        .map_err(|_| anyhow::anyhow!("{}: a {what} is text (UTF-8)", path.display()))
}

fn regexes(path: &Path, what: &str, required: bool) -> Result<Option<RegexSet>> {
    let Some(text) = text_of(path, what, required)? else {
        return Ok(None);
    };
    for (n, l) in lines(&text) {
        if let Err(e) = regex::Regex::new(l) {
            let first = e.to_string().lines().last().unwrap_or_default().to_owned();
            bail!("{}:{n}: not a regular expression: {first}", path.display());
        }
    }
    let patterns: Vec<&str> = lines(&text).map(|(_, l)| l).collect();
    RegexSet::new(&patterns)
        .map(Some)
        .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
}

impl Baseline {
    /// Reads the three files; a driver's default file that is absent expects nothing, a
    /// file named on the command line (`required`: fails, flakes, skips) must exist.
    pub fn load(fails: &Path, flakes: &Path, skips: &Path, required: [bool; 3]) -> Result<Self> {
        let mut b = Baseline::default();
        if let Some(text) = text_of(fails, "baseline", required[0])? {
            for (n, l) in lines(&text) {
                let Some((name, status)) = l.split_once(',') else {
                    bail!("{}:{n}: expected NAME,Fail or NAME,Crash", fails.display());
                };
                let status = match status.trim() {
                    "Fail" => Status::Fail,
                    "Crash" => Status::Crash,
                    other => bail!(
                        "{}:{n}: unknown status '{other}' (Fail or Crash)",
                        fails.display()
                    ),
                };
                b.fails.insert(name.trim().to_owned(), status);
            }
        }
        b.flakes = regexes(flakes, "flakes file", required[1])?;
        b.skips = regexes(skips, "skips file", required[2])?;
        Ok(b)
    }

    /// Whether the skips file names `test`.
    pub fn skipped(&self, test: &str) -> bool {
        self.skips.as_ref().is_some_and(|s| s.is_match(test))
    }

    /// The verdict on `status` for `test`.
    pub fn judge(&self, test: &str, status: Status) -> Verdict {
        let expected = self.fails.get(test).copied();
        match (status, expected) {
            (Status::Skip, _) => Verdict::Skip,
            (Status::Pass, None) => Verdict::Pass,
            (Status::Pass, Some(_)) => Verdict::UnexpectedPass,
            (s, Some(e)) if s == e => Verdict::ExpectedFail,
            _ if self.flakes.as_ref().is_some_and(|f| f.is_match(test)) => Verdict::KnownFlake,
            _ => Verdict::UnexpectedFail,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn baselines_judge_as_deqp_runner_does() {
        let d = std::env::temp_dir().join(format!("toonvk-baseline-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join("f.txt"), "# expected\ns.a,Fail\ns.c,Crash\n").unwrap();
        std::fs::write(d.join("fl.txt"), "s\\.fl.*\n").unwrap();
        std::fs::write(d.join("sk.txt"), "s\\.skip_.*\n").unwrap();
        let b = Baseline::load(
            &d.join("f.txt"),
            &d.join("fl.txt"),
            &d.join("sk.txt"),
            [true; 3],
        )
        .unwrap();
        assert_eq!(b.judge("s.a", Status::Fail), Verdict::ExpectedFail);
        assert_eq!(b.judge("s.a", Status::Pass), Verdict::UnexpectedPass);
        assert_eq!(b.judge("s.c", Status::Fail), Verdict::UnexpectedFail);
        assert_eq!(b.judge("s.flaky", Status::Fail), Verdict::KnownFlake);
        assert_eq!(b.judge("s.b", Status::Fail), Verdict::UnexpectedFail);
        assert_eq!(b.judge("s.b", Status::Pass), Verdict::Pass);
        assert!(b.skipped("s.skip_me") && !b.skipped("s.a"));
        std::fs::write(d.join("bad.txt"), "s.a,Maybe\n").unwrap();
        let e = Baseline::load(
            &d.join("bad.txt"),
            &d.join("x"),
            &d.join("y"),
            [true, false, false],
        )
        .err()
        .unwrap();
        assert!(e.to_string().contains("bad.txt:1"), "{e}");
        // A default file that is absent expects nothing; one named on the command line must
        // exist; a FIFO is refused, not waited on.
        assert!(Baseline::load(&d.join("none"), &d.join("x"), &d.join("y"), [false; 3]).is_ok());
        let e = Baseline::load(
            &d.join("none"),
            &d.join("x"),
            &d.join("y"),
            [true, false, false],
        )
        .err()
        .unwrap();
        assert!(e.to_string().contains("none"), "{e}");
    }
}
