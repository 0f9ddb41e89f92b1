//! Where validation messages go.
//!
//! The debug-utils messenger calls [`debug_callback`] for every warning or error the
//! validation layer (or the loader) reports. Each message is logged and stored in the
//! instance's [`ValidationSink`]; tests and `TOONVK_VALIDATE=1` check that it stays empty.
//! Messages known to be false positives are listed, with a reason, in [`ALLOWED`]: they are
//! logged but not stored.

use std::ffi::{c_void, CStr};
use std::sync::Mutex;

use ash::vk;

/// A message id the project deliberately ignores, with the reason it is harmless.
pub struct Allowed {
    /// The `pMessageIdName` of the message.
    pub id: &'static str,
    /// Why it is on this list (and how to reproduce it).
    pub reason: &'static str,
}

/// Messages that do not fail a test. Keep each entry justified; empty is the goal.
pub const ALLOWED: &[Allowed] = &[];

/// One message reported through the messenger.
#[derive(Clone, Debug)]
pub struct ValidationMessage {
    /// Severity as reported (`WARNING` or `ERROR`).
    pub severity: vk::DebugUtilsMessageSeverityFlagsEXT,
    /// The message id name (a VUID for validation errors).
    pub id: String,
    /// The full text.
    pub text: String,
}

impl std::fmt::Display for ValidationMessage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "[{:?}] {}: {}", self.severity, self.id, self.text)
    }
}

/// Collects the warnings and errors of one instance.
#[derive(Default, Debug)]
pub struct ValidationSink {
    messages: Mutex<Vec<ValidationMessage>>,
}

impl ValidationSink {
    /// Everything reported so far.
    pub fn messages(&self) -> Vec<ValidationMessage> {
        self.messages.lock().map(|m| m.clone()).unwrap_or_default()
    }

    /// Removes and returns everything reported so far.
    pub fn take(&self) -> Vec<ValidationMessage> {
        self.messages
            .lock()
            .map(|mut m| std::mem::take(&mut *m))
            .unwrap_or_default()
    }

    fn push(&self, message: ValidationMessage) {
        if let Ok(mut m) = self.messages.lock() {
            m.push(message);
        }
    }
}

/// The messenger callback. `user_data` points at the instance's [`ValidationSink`].
///
/// # Safety
/// Called by the Vulkan loader with valid pointers; `user_data` is the sink pointer given
/// at messenger creation, which the instance keeps alive for the messenger's lifetime.
pub(crate) unsafe extern "system" fn debug_callback(
    severity: vk::DebugUtilsMessageSeverityFlagsEXT,
    kind: vk::DebugUtilsMessageTypeFlagsEXT,
    data: *const vk::DebugUtilsMessengerCallbackDataEXT<'_>,
    user_data: *mut c_void,
) -> vk::Bool32 {
    // SAFETY: the loader passes a valid callback-data pointer for the duration of the call.
    let data = unsafe { data.as_ref() };
    let Some(data) = data else { return vk::FALSE };
    let cstr = |p: *const std::ffi::c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: non-null strings from the loader are NUL-terminated and live for the call.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let message = ValidationMessage {
        severity,
        id: cstr(data.p_message_id_name),
        text: cstr(data.p_message),
    };
    let allowed = ALLOWED.iter().any(|a| a.id == message.id);
    if severity.contains(vk::DebugUtilsMessageSeverityFlagsEXT::ERROR) {
        log::error!(target: "vulkan", "{kind:?} {message}");
    } else {
        log::warn!(target: "vulkan", "{kind:?} {message}");
    }
    if !allowed {
        // SAFETY: user_data is the `ValidationSink` the instance owns and outlives the messenger.
        if let Some(sink) = unsafe { (user_data as *const ValidationSink).as_ref() } {
            sink.push(message);
        }
    }
    // Returning FALSE lets the call proceed; the failure is recorded instead.
    vk::FALSE
}
