//! The machine a run drew on: the CPU model (lavapipe's pictures depend on it, see
//! docs/conformance.md) and the environment variables that pick lavapipe's code paths.

/// The CPU's model name as the kernel reports it.
pub fn cpu_model() -> String {
    toonvk::probes::cpu_model()
}

/// The variables that change how llvmpipe compiles and runs shaders, as `NAME=VALUE`
/// joined by spaces; "default" when none is set.
pub fn code_path() -> String {
    let mut set: Vec<String> = std::env::vars()
        .filter(|(k, _)| {
            ["LP_", "GALLIUM_", "GALLIVM_", "LVP_"]
                .iter()
                .any(|p| k.starts_with(p))
        })
        .map(|(k, v)| format!("{k}={v}"))
        .collect();
    set.sort();
    if set.is_empty() {
        "default".into()
    } else {
        set.join(" ")
    }
}
