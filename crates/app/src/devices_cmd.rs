//! `toonvk devices`: what each Vulkan device offers this renderer, and which one is picked.

use anyhow::Result;
use vk_core::device::{choose, enumerate};
use vk_core::instance::{Instance, InstanceDesc};
use vk_core::validation::ValidationMessage;

use crate::cli::DeviceArgs;

/// Lists the devices; returns the validation messages.
pub fn run(args: &DeviceArgs, validate: bool) -> Result<Vec<ValidationMessage>> {
    let instance = Instance::new(&InstanceDesc {
        validation: validate,
        extensions: vec![],
    })?;
    let list = enumerate(&instance)?;
    let yes = |b: bool| if b { "yes" } else { "no" };
    for (i, d) in list.iter().enumerate() {
        println!("[{i}] {}", d.name);
        println!("    type              {:?}", d.device_type);
        println!("    driver            {:?} ({})", d.driver_id, d.driver);
        let how = match (d.level, d.usable()) {
            (_, false) => format!("  (not usable: {})", d.unusable_reason()),
            (Some(vk_core::device::ApiLevel::Core13), _) => "  (1.3 core commands)".to_owned(),
            _ => "  (as 1.2, with the 1.3 commands from VK_KHR_dynamic_rendering, VK_KHR_synchronization2, VK_EXT_extended_dynamic_state, VK_KHR_maintenance4)".to_owned(),
        };
        println!("    Vulkan            {}{how}", d.api_version_string());
        println!("    wideLines         {}", yes(d.features.wide_lines));
        println!(
            "    fillModeNonSolid  {}",
            yes(d.features.fill_mode_non_solid)
        );
        println!("    depthBiasClamp    {}", yes(d.features.depth_bias_clamp));
        println!(
            "    samplerAnisotropy {}",
            yes(d.features.sampler_anisotropy)
        );
        println!(
            "    lineWidthRange    [{}, {}] step {}",
            d.line_width_range[0], d.line_width_range[1], d.line_width_granularity
        );
        println!("    MSAA              {:?}", d.msaa_samples);
    }
    let choice = crate::cli::device_choice(args.device.as_deref());
    match choose(&list, &choice) {
        Ok(i) => println!("picked: [{i}] {} ({choice:?})", list[i].name),
        Err(e) => println!("picked: none: {e}"),
    }
    let sink = instance.sink().clone();
    drop(instance);
    Ok(sink.take())
}
