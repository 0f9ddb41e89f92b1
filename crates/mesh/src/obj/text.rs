//! The lines of an OBJ or MTL file as both formats read them: an optional UTF-8 byte-order
//! mark, `\n` or `\r\n` endings, `\` joining a line to the next, `#` comments, and text
//! that is not UTF-8 read as Latin-1 (old exporters write names that way).

use std::borrow::Cow;

/// One logical line: its 1-based number in the file and its text without the comment.
pub struct Line<'a> {
    /// 1-based number of the (first) physical line.
    pub number: usize,
    /// The text, comment removed, surrounding space trimmed.
    pub text: Cow<'a, str>,
}

/// Splits `bytes` into logical lines. Returns an error naming the line if it holds binary
/// data (control bytes other than tab, carriage return and form feed outside comments).
pub fn lines(bytes: &[u8]) -> impl Iterator<Item = Result<Line<'_>, (usize, String)>> {
    lines_at(without_bom(bytes), 1)
}

/// `bytes` without a leading UTF-8 byte-order mark.
pub fn without_bom(bytes: &[u8]) -> &[u8] {
    bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes)
}

/// [`lines`] of a piece of a file that starts at physical line `first_line` (no
/// byte-order mark is looked for).
pub fn lines_at(
    bytes: &[u8],
    first_line: usize,
) -> impl Iterator<Item = Result<Line<'_>, (usize, String)>> {
    let mut physical = physical_lines(bytes)
        .enumerate()
        .map(move |(k, line)| (k + first_line - 1, line))
        .peekable();
    std::iter::from_fn(move || loop {
        let (k, first) = physical.next()?;
        let mut raw: Cow<[u8]> = Cow::Borrowed(strip_comment(first));
        // `\` at the end continues the statement on the next line.
        while raw.trim_ascii_end().ends_with(b"\\") {
            let mut joined = raw.trim_ascii_end().to_vec();
            joined.pop();
            joined.push(b' ');
            if let Some((_, next)) = physical.next() {
                joined.extend_from_slice(strip_comment(next));
            }
            raw = Cow::Owned(joined);
        }
        let number = k + 1;
        let trimmed = raw.trim_ascii();
        if trimmed.is_empty() {
            continue;
        }
        if let Some(col) = trimmed
            .iter()
            .position(|&b| b < 0x20 && !matches!(b, b'\t' | b'\r' | 0x0c))
        {
            return Some(Err((
                number,
                format!(
                    "binary data (byte 0x{:02x} at column {}): not a text file",
                    trimmed[col],
                    col + 1
                ),
            )));
        }
        let text = match &raw {
            Cow::Borrowed(b) => decode(b.trim_ascii()),
            Cow::Owned(v) => Cow::Owned(decode(v.trim_ascii()).into_owned()),
        };
        return Some(Ok(Line { number, text }));
    })
}

/// The physical lines of `bytes`, split at `\n` (as `split` would, found with `memchr`: a
/// model file is megabytes of lines).
fn physical_lines(bytes: &[u8]) -> impl Iterator<Item = &[u8]> {
    let mut rest = Some(bytes);
    std::iter::from_fn(move || {
        let r = rest?;
        match memchr::memchr(b'\n', r) {
            Some(i) => {
                rest = Some(&r[i + 1..]);
                Some(&r[..i])
            }
            None => {
                rest = None;
                Some(r)
            }
        }
    })
}

/// Whether the physical line `line` continues on the next (ends with `\`, outside a comment).
pub fn continues(line: &[u8]) -> bool {
    strip_comment(line).trim_ascii_end().ends_with(b"\\")
}

/// The line up to a `#` that starts the line or follows white space.
fn strip_comment(line: &[u8]) -> &[u8] {
    if memchr::memchr(b'#', line).is_none() {
        return line;
    }
    let mut prev_space = true;
    for (i, &b) in line.iter().enumerate() {
        if b == b'#' && prev_space {
            return &line[..i];
        }
        prev_space = b.is_ascii_whitespace();
    }
    line
}

/// UTF-8 if it is, Latin-1 otherwise (every byte is a Latin-1 character).
fn decode(bytes: &[u8]) -> Cow<'_, str> {
    match std::str::from_utf8(bytes) {
        Ok(s) => Cow::Borrowed(s),
        Err(_) => Cow::Owned(bytes.iter().map(|&b| b as char).collect()),
    }
}

/// The first word and the rest of a line (the rest trimmed).
pub fn split_key(text: &str) -> (&str, &str) {
    let text = text.trim();
    match text.find(|c: char| c.is_ascii_whitespace()) {
        Some(i) => (&text[..i], text[i..].trim()),
        None => (text, ""),
    }
}

/// How many warnings of one kind are listed before they are only counted.
const LISTED: usize = 5;

/// Warnings of one kind: the first few in full, then a count.
#[derive(Default)]
pub struct Repeated {
    pub seen: usize,
    pub first: Vec<String>,
}

impl Repeated {
    /// Counts one warning at `line`; keeps the text of the first few.
    pub fn add(&mut self, line: usize, what: String) {
        self.seen += 1;
        if self.first.len() < LISTED {
            self.first.push(format!("line {line}: {what}"));
        }
    }
    /// Adds the warnings of a later part of the file.
    pub fn extend(&mut self, later: Repeated) {
        self.seen += later.seen;
        let room = LISTED - self.first.len();
        self.first.extend(later.first.into_iter().take(room));
    }
    /// Moves the kept warnings into `out`, and a line counting the rest.
    pub fn flush(self, out: &mut Vec<String>, summary: &str) {
        let more = self.seen - self.first.len();
        out.extend(self.first);
        if more > 0 {
            out.push(format!("{more} more {summary}"));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn collect(bytes: &[u8]) -> Vec<(usize, String)> {
        lines(bytes)
            .map(|l| {
                l.map(|l| (l.number, l.text.into_owned()))
                    .unwrap_or_else(|e| e)
            })
            .collect()
    }

    #[test]
    fn bom_crlf_comments_and_continuations() {
        let text =
            b"\xEF\xBB\xBFv 1 2 3\r\n# a comment \xE9\n\nf 1 \\\n 2 3 # trailing\nusemtl caf\xE9\n";
        assert_eq!(
            collect(text),
            vec![
                (1, "v 1 2 3".to_owned()),
                (4, "f 1   2 3".to_owned()),
                (6, "usemtl café".to_owned())
            ]
        );
    }

    #[test]
    fn binary_data_names_its_line() {
        let got = collect(b"v 0 0 0\n\x00\x01\x02garbage\n");
        assert_eq!(got[1].0, 2);
        assert!(
            got[1].1.contains("binary data (byte 0x00 at column 1)"),
            "{got:?}"
        );
    }
}
