//! `toonvk explain` says every value it prints comes from what the frame recorded: so every
//! `vkCmd*` the recorder makes must also be written to its trace. This reads the recorder's
//! source: each command called there (`.cmd_set_scissor(`) has as many trace entries
//! (`"vkCmdSetScissor"`) as call sites, and each barrier call site a `log_barrier`.

use std::collections::BTreeMap;

fn camel(snake: &str) -> String {
    snake
        .split('_')
        .map(|w| {
            let mut c = w.chars();
            c.next()
                .map(|f| f.to_ascii_uppercase().to_string() + c.as_str())
                .unwrap_or_default()
        })
        .collect()
}

#[test]
fn every_command_the_recorder_makes_is_traced() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/record");
    let mut calls: BTreeMap<String, usize> = BTreeMap::new();
    let mut logged: BTreeMap<String, usize> = BTreeMap::new();
    let (mut barriers, mut barrier_logs) = (0, 0);
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let src = std::fs::read_to_string(&path).unwrap();
        for (i, _) in src.match_indices(".cmd_") {
            let name: String = src[i + 5..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if !src[i + 5 + name.len()..].starts_with('(') {
                continue;
            }
            match name.as_str() {
                // Debug labels are markers for tools, not commands of the frame.
                "begin_debug_utils_label" | "end_debug_utils_label" => {}
                "pipeline_barrier2" => barriers += 1,
                n => *calls.entry(format!("vkCmd{}", camel(n))).or_default() += 1,
            }
        }
        barriers += src.matches("image_barrier(self.device").count();
        *calls.entry("vkCmdCopyImageToBuffer".into()).or_default() += src
            .matches("crate::commands::copy_image_to_buffer(")
            .count();
        barrier_logs += src.matches("self.log_barrier(").count();
        for (i, _) in src.match_indices("\"vkCmd") {
            let name: String = src[i + 1..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric())
                .collect();
            // Only the names given to the trace (`self.log("vkCmd…"`), not those in
            // the recorder's checks' messages.
            let logs = src[..i].trim_end().ends_with("log(");
            if logs && name != "vkCmdPipelineBarrier2" {
                *logged.entry(name).or_default() += 1;
            }
        }
    }
    assert!(
        calls.len() > 10,
        "the scan found the recorder's commands: {calls:?}"
    );
    assert_eq!(calls, logged, "commands called (left) and traced (right)");
    assert_eq!(
        barriers, barrier_logs,
        "barrier call sites and their log_barrier"
    );
}
