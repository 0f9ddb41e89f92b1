//! The frame as a diagram (SVG), drawn from its recorded steps: the passes in recording
//! order, when rendering is on with each scope's load and store ops, and every barrier with
//! the hazard it prevents. `docs/frame.svg` is this for the report style; a test fails when
//! it is stale.

use super::{Explanation, Step};

/// Pixels per recorded command along the time axis.
const DX: f32 = 20.0;
const LEFT: f32 = 110.0;

fn esc(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The spans of consecutive steps of one pass: (pass, first step, last step).
fn passes(steps: &[Step]) -> Vec<(&str, usize, usize)> {
    let mut out: Vec<(&str, usize, usize)> = Vec::new();
    for (i, s) in steps.iter().enumerate() {
        match out.last_mut() {
            Some(last) if last.0 == s.pass => last.2 = i,
            _ => out.push((&s.pass, i, i)),
        }
    }
    out
}

impl Explanation {
    /// The diagram of the recorded frame.
    pub fn svg(&self) -> String {
        let steps = &self.steps;
        let x = |i: usize| LEFT + DX * i as f32;
        let barriers: Vec<(usize, &Step)> = steps
            .iter()
            .enumerate()
            .filter(|(_, s)| s.call == "vkCmdPipelineBarrier2")
            .collect();
        // Wide enough for the legend's longest line too (about 6.6 px a character).
        let longest = barriers
            .iter()
            .map(|(_, s)| s.pass.len() + s.args.len() + s.why.len() + 10)
            .max()
            .unwrap_or(0);
        let width = (x(steps.len()) + 40.0).max(6.6 * longest as f32 + 20.0);
        let legend_top = 250.0;
        let height = legend_top + 18.0 * barriers.len() as f32 + 30.0;
        let mut s = format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" \
             viewBox=\"0 0 {width:.0} {height:.0}\" font-family=\"sans-serif\" font-size=\"12\">\n\
             <title>{} frame on {}: passes, rendering scopes and barriers in recording order</title>\n\
             <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
            esc(&self.style),
            esc(&self.driver)
        );
        for (row, label) in [(40.0, "passes"), (74.0, "attachments"), (182.0, "barriers")] {
            s += &format!("<text x=\"8\" y=\"{row}\" font-weight=\"bold\">{label}</text>\n");
        }
        // The passes, alternating shades, each with its name and command count.
        for (k, (name, a, b)) in passes(steps).into_iter().enumerate() {
            let fill = if k % 2 == 0 { "#dde7f3" } else { "#f3e7dd" };
            let (x0, x1) = (x(a), x(b + 1));
            s += &format!(
                "<rect x=\"{x0:.1}\" y=\"20\" width=\"{:.1}\" height=\"36\" fill=\"{fill}\" stroke=\"#555\"><title>{}: {} commands</title></rect>\n",
                x1 - x0,
                esc(name),
                b + 1 - a
            );
            // Names where they fit (a one-command pass keeps only its tooltip).
            if x1 - x0 >= 7.0 * name.len() as f32 {
                s += &format!(
                    "<text x=\"{:.1}\" y=\"36\">{}</text><text x=\"{:.1}\" y=\"50\" fill=\"#555\">{} commands</text>\n",
                    x0 + 3.0,
                    esc(name),
                    x0 + 3.0,
                    b + 1 - a
                );
            }
        }
        // Rendering scopes: from vkCmdBeginRendering to vkCmdEndRendering, with their ops.
        let mut open: Option<(usize, &str)> = None;
        for (i, st) in steps.iter().enumerate() {
            match st.call.as_str() {
                "vkCmdBeginRendering" => open = Some((i, st.args.as_str())),
                "vkCmdEndRendering" => {
                    if let Some((a, args)) = open.take() {
                        let load = if args.contains("loadOp CLEAR") {
                            "CLEAR"
                        } else {
                            "LOAD"
                        };
                        let store = if args.contains("depth loadOp CLEAR to 1.0, storeOp STORE")
                            || args.contains("depth loadOp LOAD, storeOp STORE")
                        {
                            "STORE"
                        } else {
                            "DONT_CARE"
                        };
                        let (x0, x1) = (x(a), x(i + 1));
                        s += &format!(
                            "<rect x=\"{x0:.1}\" y=\"90\" width=\"{:.1}\" height=\"14\" fill=\"#9fc59f\"/>\n\
                             <rect x=\"{x0:.1}\" y=\"108\" width=\"{:.1}\" height=\"14\" fill=\"#c5b39f\"/>\n\
                             <text x=\"{x0:.1}\" y=\"86\" font-size=\"10\">colour {load} / depth {load}</text>\n\
                             <text x=\"{:.1}\" y=\"136\" font-size=\"10\" text-anchor=\"end\">colour STORE / depth {store}</text>\n",
                            x1 - x0,
                            x1 - x0,
                            x1
                        );
                    }
                }
                _ => {}
            }
        }
        s += "<text x=\"8\" y=\"101\" font-size=\"10\">colour</text><text x=\"8\" y=\"119\" font-size=\"10\">depth</text>\n";
        // The barriers: a numbered mark on the time axis, and the legend below.
        for (n, (i, st)) in barriers.iter().enumerate() {
            let cx = x(*i) + DX / 2.0;
            s += &format!(
                "<line x1=\"{cx:.1}\" y1=\"20\" x2=\"{cx:.1}\" y2=\"168\" stroke=\"#c33\" stroke-dasharray=\"2,2\"/>\n\
                 <circle cx=\"{cx:.1}\" cy=\"178\" r=\"7\" fill=\"#c33\"/>\n\
                 <text x=\"{cx:.1}\" y=\"182\" fill=\"white\" font-size=\"9\" text-anchor=\"middle\">{}</text>\n",
                n + 1
            );
            s += &format!(
                "<text x=\"8\" y=\"{:.1}\"><tspan font-weight=\"bold\">{} ({})</tspan> {}: {}</text>\n",
                legend_top + 18.0 * n as f32,
                n + 1,
                esc(&st.pass),
                esc(&st.args),
                esc(&st.why)
            );
        }
        s += &format!(
            "<text x=\"8\" y=\"{:.1}\" fill=\"#555\">Generated by toonvk explain --format svg --style {} from the commands the frame recorded.</text>\n</svg>\n",
            height - 10.0,
            esc(&self.style)
        );
        s
    }
}
