//! The panel driven through egui's own input: frames run with simulated clicks and drags
//! on named widgets (found by the rectangles the form records), no window, no Vulkan.

use egui::{Event, Modifiers, PointerButton, Pos2, Rect, Vec2};
use toonvk::Style;

use super::ui::{show, PanelAction, PanelState};
use toonvk::style::schema::key_paths;

/// A screen tall enough that no section scrolls out of view.
const SCREEN: Vec2 = Vec2::new(420.0, 9000.0);

fn frame(ctx: &egui::Context, state: &mut PanelState, events: Vec<Event>) -> Vec<PanelAction> {
    let input = egui::RawInput {
        screen_rect: Some(Rect::from_min_size(Pos2::ZERO, SCREEN)),
        events,
        ..Default::default()
    };
    let mut actions = Vec::new();
    let _ = ctx.run(input, |ctx| actions = show(ctx, state));
    actions
}

fn button(at: Pos2, pressed: bool) -> Event {
    Event::PointerButton {
        pos: at,
        button: PointerButton::Primary,
        pressed,
        modifiers: Modifiers::default(),
    }
}

/// The centre of widget `key` in the last frame.
fn at(state: &PanelState, key: &str) -> Pos2 {
    state
        .form
        .rects
        .get(key)
        .unwrap_or_else(|| panic!("no widget {key} was laid out"))
        .center()
}

/// A click on widget `key`: move there, press, release, each in its own frame. Returns the
/// actions of the frames.
fn click(ctx: &egui::Context, state: &mut PanelState, key: &str) -> Vec<PanelAction> {
    let p = at(state, key);
    let mut actions = frame(ctx, state, vec![Event::PointerMoved(p)]);
    actions.extend(frame(ctx, state, vec![button(p, true)]));
    actions.extend(frame(ctx, state, vec![button(p, false)]));
    actions.extend(frame(ctx, state, vec![]));
    actions
}

fn styles(actions: Vec<PanelAction>) -> Vec<Style> {
    actions
        .into_iter()
        .filter_map(|a| match a {
            PanelAction::Style(s) => Some(*s),
            _ => None,
        })
        .collect()
}

fn panel() -> (egui::Context, PanelState) {
    let ctx = egui::Context::default();
    let mut state = PanelState::new(&Style::report(), "builtin:sphere");
    // Two frames: egui lays out, then knows every size.
    frame(&ctx, &mut state, vec![]);
    frame(&ctx, &mut state, vec![]);
    (ctx, state)
}

/// Every key `toonvk style report` prints has a widget once the sections are open: the
/// widgets come from the schema and the style's tree, and none is missing.
#[test]
fn every_key_of_the_report_style_has_a_widget() {
    let (ctx, mut state) = panel();
    click(&ctx, &mut state, "button:expand all");
    frame(&ctx, &mut state, vec![]);
    let tree = toml::Value::try_from(Style::report()).unwrap();
    let screen = Rect::from_min_size(Pos2::ZERO, SCREEN);
    for path in key_paths(&tree) {
        let rect = state
            .form
            .rects
            .get(&path)
            .unwrap_or_else(|| panic!("`{path}` of `toonvk style report` has no widget"));
        assert!(
            rect.area() > 0.0 && screen.contains_rect(*rect),
            "{path}: its widget {rect:?} is not on the screen"
        );
    }
}

#[test]
fn a_click_on_a_line_type_turns_it_on() {
    let (ctx, mut state) = panel();
    let changed = styles(click(&ctx, &mut state, "lines.suggestive"));
    assert_eq!(changed.len(), 1, "one click, one style change");
    assert!(
        changed[0].lines.suggestive,
        "the click turned suggestive contours on"
    );
    let mut expected = Style::report();
    expected.lines.suggestive = true;
    assert_eq!(changed[0], expected, "and nothing else changed");
}

#[test]
fn a_drag_on_the_outline_width_changes_it() {
    let (ctx, mut state) = panel();
    click(&ctx, &mut state, "section:outline");
    frame(&ctx, &mut state, vec![]);
    let p = at(&state, "outline.width");
    let mut actions = frame(&ctx, &mut state, vec![Event::PointerMoved(p)]);
    actions.extend(frame(&ctx, &mut state, vec![button(p, true)]));
    for dx in [10.0, 20.0, 30.0] {
        let q = p + Vec2::new(dx, 0.0);
        actions.extend(frame(&ctx, &mut state, vec![Event::PointerMoved(q)]));
    }
    let q = p + Vec2::new(30.0, 0.0);
    actions.extend(frame(&ctx, &mut state, vec![button(q, false)]));
    let changed = styles(actions);
    let last = changed.last().expect("the drag changed the style");
    assert!(
        last.outline.width > Style::report().outline.width,
        "dragged right, the width grew: {}",
        last.outline.width
    );
    state.show_style(last);
    assert_eq!(
        state.tree.get("outline").and_then(|o| o.get("width")),
        Some(&toml::Value::Float(last.outline.width as f64))
    );
}

#[test]
fn the_save_button_asks_to_save_the_style() {
    let (ctx, mut state) = panel();
    let actions = click(&ctx, &mut state, "button:save style");
    assert_eq!(
        actions,
        vec![PanelAction::SaveStyle("toonvk-style.toml".into())]
    );
}

/// An edit validation refuses is shown and not applied; the next valid one applies.
#[test]
fn an_invalid_edit_is_shown_not_applied() {
    let (ctx, mut state) = panel();
    // The clamp's low end above its high end (each in range alone).
    state.tree["lighting"]["clamp"] = toml::Value::Array(vec![0.9.into(), 0.5.into()]);
    click(&ctx, &mut state, "section:lighting");
    let p = at(&state, "lighting.shininess");
    let mut actions = frame(&ctx, &mut state, vec![Event::PointerMoved(p)]);
    actions.extend(frame(&ctx, &mut state, vec![button(p, true)]));
    actions.extend(frame(
        &ctx,
        &mut state,
        vec![Event::PointerMoved(p + Vec2::new(20.0, 0.0))],
    ));
    actions.extend(frame(
        &ctx,
        &mut state,
        vec![button(p + Vec2::new(20.0, 0.0), false)],
    ));
    assert!(styles(actions).is_empty(), "an invalid style was applied");
    let e = state.error.clone().expect("the error is shown");
    assert!(e.contains("lighting.clamp"), "{e}");
}
