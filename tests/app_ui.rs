//! Native UI tests of the app with egui_kittest on a real wgpu renderer (Mesa lavapipe here).
#![cfg(feature = "app")]
#![allow(clippy::unwrap_used, clippy::expect_used)]

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use uam_comfort::analyses::report::report;
use uam_comfort::analyses::seat_response::coupled_modes;
use uam_comfort::app::{Tab, UamComfortApp};
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::iso2631::Weighting;
use uam_comfort::model::ComponentSpec;
use uam_comfort::model::components::CushionTopology;

fn harness() -> Harness<'static, UamComfortApp> {
    Harness::builder()
        .with_size([1400.0, 850.0])
        .wgpu()
        .build_eframe(|cc| UamComfortApp::new(cc))
}

/// The app with the Modes tab (mode table and 3-D view) open.
fn modes_harness() -> Harness<'static, UamComfortApp> {
    let mut h = harness();
    h.run_steps(2);
    h.get_by_label("Modes").click();
    h.run_steps(2);
    h
}

fn pilot_a_v(h: &Harness<'static, UamComfortApp>, flight: usize) -> f64 {
    let r = h.state().report(1.0).report.expect("a report").value();
    r["conditions"][flight]["occupants"][0]["a_v_m_s2"]
        .as_f64()
        .expect("a_v")
}

/// Choosing the "replace" cushion topology by its label changes the verdict to exactly what the
/// core computes for that scenario (a fresh assembly and report, 1e-12 relative: the same code
/// on the same numbers, only the component cache differs); undo restores the paper's value.
#[test]
fn changing_the_cushion_topology_moves_the_verdict_as_the_core_says() {
    let mut h = harness();
    h.run_steps(2);
    let before = pilot_a_v(&h, 0);
    assert!((before - 0.3414).abs() < 1e-4, "paper cruise a_v: {before}");
    h.get_by_label("replace").click();
    h.run_steps(3);
    let after = pilot_a_v(&h, 0);
    let mut spec = h.state().session.spec.clone();
    for c in &mut spec.components {
        if let ComponentSpec::Seat(s) = &mut c.model {
            assert_eq!(s.cushion_topology, CushionTopology::Replace);
            s.cushion_topology = CushionTopology::Replace;
        }
    }
    let sys = assemble(&spec).expect("assembles").system;
    let want = report(&spec, &sys, &coupled_modes(&sys).expect("modes")).expect("report");
    let want = want.conditions[0].occupants[0].a_v_m_s2;
    assert!((after - want).abs() <= 1e-12 * want, "{after} vs {want}");
    assert!(
        (after - before).abs() > 1e-3 * before,
        "the verdict must move: {before} → {after}"
    );
    h.get_by_label("Undo").click();
    h.run_steps(3);
    assert!((pilot_a_v(&h, 0) - before).abs() <= 1e-12 * before);
}

/// Clicking the "Wd" weighting button selects Wd, and the published core value follows the
/// filter (independently: Wd at 4 Hz is 0.512 in ISO 2631-1 Table 3).
#[test]
fn clicking_a_weighting_changes_the_state_and_the_core_value() {
    let mut h = harness();
    h.run_steps(2);
    assert_eq!(h.state().weighting, Weighting::Wk);
    assert!(h.state().view_ready, "wgpu render state missing in kittest");
    h.get_by_label("Weightings").click();
    h.run_steps(2);
    assert_eq!(h.state().tab, Tab::Weightings);
    h.get_by_label("Wd").click();
    h.run_steps(2);
    assert_eq!(h.state().weighting, Weighting::Wd);
    let report = h.state().report(1.0);
    assert_eq!(report.weighting, "Wd");
    assert!((report.freq_hz - 4.0).abs() < 1e-12);
    assert!((report.weighting_magnitude - 0.512).abs() < 0.0006);
}

/// The rendered frame shows the wgpu view: inside its rectangle, a good share of pixels differ
/// from the view's background (the vehicle is drawn by our own pipeline, not by egui).
#[test]
fn wgpu_view_is_drawn_in_the_frame() {
    let mut h = harness();
    h.run_steps(2);
    h.get_by_label("Modes").click();
    h.run_steps(3);
    let image = match h.render() {
        Ok(image) => image,
        Err(e) => panic!("kittest render failed: {e}"),
    };
    let rect = h.state().report(1.0).widgets["mode_view"];
    let ppp = image.width() as f32 / 1400.0;
    let (x0, y0) = ((rect.x * ppp) as u32, (rect.y * ppp) as u32);
    let (x1, y1) = (
        ((rect.x + rect.w) * ppp) as u32,
        ((rect.y + rect.h) * ppp) as u32,
    );
    let bg = image.get_pixel(x0 + 2, y0 + 2).0;
    let mut differing = 0usize;
    let mut total = 0usize;
    for y in y0..y1.min(image.height()) {
        for x in x0..x1.min(image.width()) {
            total += 1;
            let p = image.get_pixel(x, y).0;
            if (0..3).any(|c| p[c].abs_diff(bg[c]) > 24) {
                differing += 1;
            }
        }
    }
    let share = differing as f64 / total.max(1) as f64;
    eprintln!("mode view: {differing} of {total} pixels differ from the background");
    assert!(
        share > 0.01,
        "only {differing} of {total} pixels differ from the background"
    );
}

/// Clicking a row of the mode list selects that mode in the viewer, and the published report
/// follows (the row text carries the core's frequency, so this also ties list and model).
#[test]
fn clicking_a_mode_row_selects_the_mode() {
    let mut h = modes_harness();
    h.run_steps(2);
    let before = h.state().mode_viewer.report();
    assert_eq!(
        before.selected_mode,
        Some(6),
        "first elastic mode preselected"
    );
    assert!(before.vertices > 1000, "{} vertices", before.vertices);
    let f = match h.state().report(1.0).mode_viewer {
        Some(r) => r,
        None => panic!("no mode viewer report"),
    };
    assert_eq!(f.selected_mode, Some(6));
    // Mode 9 of the paper vehicle (index 8): 6.43 Hz, airframe.
    match h.get_all_by_label_contains("6.43 Hz").next() {
        Some(row) => row.click(),
        None => panic!("no mode row with 6.43 Hz"),
    }
    h.run_steps(2);
    let after = h.state().mode_viewer.report();
    assert_eq!(after.selected_mode, Some(8));
    assert!((after.frequency_hz.unwrap_or(0.0) - 6.4275).abs() < 1e-3);
    assert!(h.state().report(1.0).widgets.contains_key("mode_row_8"));
}

/// The animation runs: two frames a few steps apart differ inside the 3-D view.
#[test]
fn the_3d_view_animates() {
    let mut h = modes_harness();
    h.run_steps(3);
    let a = match h.render() {
        Ok(i) => i,
        Err(e) => panic!("render failed: {e}"),
    };
    if let Some(dir) = std::env::var_os("UAM_SAVE_FRAMES") {
        let _ = a.save(std::path::Path::new(&dir).join("app_ui_frame.png"));
    }
    // egui's input time advances by the harness step (1/60 s).
    h.run_steps(20);
    let b = match h.render() {
        Ok(i) => i,
        Err(e) => panic!("render failed: {e}"),
    };
    let rect = h.state().report(1.0).widgets["mode_view"];
    let ppp = a.width() as f32 / 1400.0;
    let mut changed = 0usize;
    for y in (rect.y * ppp) as u32..(((rect.y + rect.h) * ppp) as u32).min(a.height()) {
        for x in (rect.x * ppp) as u32..(((rect.x + rect.w) * ppp) as u32).min(a.width()) {
            if a.get_pixel(x, y) != b.get_pixel(x, y) {
                changed += 1;
            }
        }
    }
    eprintln!("3-D view: {changed} pixels changed over 20 steps");
    assert!(changed > 100, "only {changed} pixels changed");
}

/// Light theme: the view's background follows `ui.visuals()` (light) and the vehicle is still
/// drawn with contrast against it.
#[test]
fn the_3d_view_is_readable_on_the_light_theme() {
    let mut h = modes_harness();
    h.ctx.set_theme(eframe::egui::Theme::Light);
    h.run_steps(3);
    let image = match h.render() {
        Ok(image) => image,
        Err(e) => panic!("kittest render failed: {e}"),
    };
    let rect = h.state().report(1.0).widgets["mode_view"];
    let ppp = image.width() as f32 / 1400.0;
    let (x0, y0) = ((rect.x * ppp) as u32, (rect.y * ppp) as u32);
    let (x1, y1) = (
        ((rect.x + rect.w) * ppp) as u32,
        ((rect.y + rect.h) * ppp) as u32,
    );
    let bg = image.get_pixel(x1 - 3, y0 + 3).0;
    assert!(
        bg[0] > 200 && bg[1] > 200 && bg[2] > 200,
        "background {bg:?} is not light"
    );
    let mut differing = 0usize;
    for y in y0..y1.min(image.height()) {
        for x in x0..x1.min(image.width()) {
            let p = image.get_pixel(x, y).0;
            if (0..3).map(|c| p[c].abs_diff(bg[c]) as u32).sum::<u32>() > 120 {
                differing += 1;
            }
        }
    }
    let total = ((x1 - x0) * (y1 - y0)) as usize;
    eprintln!("light theme: {differing} of {total} pixels contrast with the background");
    assert!(differing as f64 > 0.01 * total as f64);
}

/// The operating deflection shape the app hands the viewer (forced response to the four engines'
/// 160 N 1P thrust at the cruise incidence, at 10 Hz) is shown and published; its largest motion
/// is physical: above the quasi-static 0.4 mm of a 100 kg engine shaken by 160 N at 10 Hz
/// (F/(m ω²)) and below a centimetre (the 9.76 Hz wing mode, 2 % damping, amplifies at most ~25×).
#[test]
fn operating_shape_is_shown_at_the_chosen_frequency() {
    use uam_comfort::app::view::ShapeKind;
    let mut h = modes_harness();
    h.run_steps(2);
    h.state_mut()
        .mode_viewer
        .set_shape_kind(ShapeKind::Operating);
    h.state_mut().mode_viewer.set_operating_frequency(10.0);
    h.run_steps(2);
    let r = h.state().mode_viewer.report();
    assert_eq!(r.kind, ShapeKind::Operating);
    assert_eq!(r.operating_freq_hz, Some(10.0));
    assert!(
        r.max_amplitude > 1e-4 && r.max_amplitude < 1e-2,
        "max |u| = {} m",
        r.max_amplitude
    );
    eprintln!("ODS at 10 Hz: max |u| = {:.3e} m", r.max_amplitude);
}

/// Hovering a node picks it: the pointer placed where the viewer drew the airframe's tail node
/// makes the report name `airframe/tail` (or `airframe/tail_rotor`, 0.2 m above it, within the
/// picking radius).
#[test]
fn hovering_a_node_picks_it() {
    let mut h = modes_harness();
    h.run_steps(3);
    // The animated mode (7, pilot) barely moves the tail between two frames: well within the
    // 12-point picking radius.
    let projected = (0..200)
        .filter(|&i| h.state().mode_viewer.node_screen_pos(i).is_some())
        .count();
    assert!(projected > 30, "{projected} nodes projected");
    let tail = 9; // airframe/tail in sys.nodes order (the paper scenario lists it tenth)
    let pos = match h.state().mode_viewer.node_screen_pos(tail) {
        Some(p) => p,
        None => panic!("tail not projected"),
    };
    h.hover_at(pos);
    h.run_steps(1);
    let picked = h.state().mode_viewer.report().picked_node;
    assert!(
        picked
            .as_deref()
            .is_some_and(|p| p.starts_with("airframe/tail")),
        "{picked:?}"
    );
}

/// The damped complex shape of the selected mode (mode 7, pilot, ζ = 19 %) is computed and drawn
/// without falling back to the undamped shape.
#[test]
fn damped_complex_shape_is_shown() {
    use uam_comfort::app::view::ShapeKind;
    let mut h = modes_harness();
    h.run_steps(2);
    h.state_mut()
        .mode_viewer
        .set_shape_kind(ShapeKind::DampedComplex);
    h.run_steps(2);
    let r = h.state().mode_viewer.report();
    assert_eq!(r.kind, ShapeKind::DampedComplex);
    assert_eq!(r.selected_mode, Some(6));
    assert!(r.max_amplitude > 0.0);
    assert!(r.status.is_empty(), "fell back: {}", r.status);
}

/// The core's report of `spec` on a fresh assembly (no component cache): the oracle the app's
/// verdict must equal.
fn fresh_report(spec: &uam_comfort::model::VehicleSpec) -> uam_comfort::analyses::report::Report {
    let sys = assemble(spec).expect("assembles").system;
    report(spec, &sys, &coupled_modes(&sys).expect("modes")).expect("report")
}

/// Every occupant's a_v in every flight condition of the app's published report and of `want`
/// agree to 1e-12 relative (the same code on the same numbers; only the component cache
/// differs), and the worst seat is the same.
fn assert_verdict_equals(
    h: &Harness<'static, UamComfortApp>,
    want: &uam_comfort::analyses::report::Report,
) {
    let got = h.state().report(1.0).report.expect("a report").value();
    assert_eq!(
        got["conditions"].as_array().map(Vec::len),
        Some(want.conditions.len())
    );
    for (c, wc) in want.conditions.iter().enumerate() {
        let occ = &got["conditions"][c]["occupants"];
        assert_eq!(occ.as_array().map(Vec::len), Some(wc.occupants.len()));
        for (o, wo) in wc.occupants.iter().enumerate() {
            assert_eq!(occ[o]["occupant"], wo.occupant.as_str());
            let a = occ[o]["a_v_m_s2"].as_f64().expect("a_v");
            let b = wo.a_v_m_s2;
            assert!(
                (a - b).abs() <= 1e-12 * b,
                "{} in {}: {a} vs {b}",
                wo.occupant,
                wc.flight.name
            );
        }
        assert_eq!(
            got["conditions"][c]["worst_occupant"],
            wc.worst_occupant.as_str()
        );
    }
}

/// A rotor and a seat added through the UI (the "Rotors" and "Seats" sections' buttons) enter
/// the scenario, the verdict lists the new seat and equals a fresh core report of the edited
/// scenario (1e-12), and two undos restore the paper's scenario and numbers.
#[test]
fn adding_a_rotor_and_a_seat_moves_the_verdict_as_the_core_says() {
    let mut h = harness();
    h.run_steps(2);
    let paper = h.state().session.spec.clone();
    let before = pilot_a_v(&h, 0);
    h.get_by_label("Rotors").click_accesskit();
    h.run_steps(2);
    h.get_by_label("Add rotor").click_accesskit();
    h.run_steps(3);
    let op = h.state().session.spec.operation_or_default();
    assert_eq!(
        op.rotors.len(),
        5,
        "a fifth rotor: {:?}",
        h.state().field_errors
    );
    assert_eq!(op.rotors[4].name, "rotor");
    h.get_by_label("Seats").click_accesskit();
    h.run_steps(2);
    h.get_by_label("Add seat").click_accesskit();
    h.run_steps(3);
    let spec = h.state().session.spec.clone();
    let occupants = uam_comfort::analyses::report::occupants(&spec);
    assert_eq!(occupants, ["pilot", "seat"], "{:?}", h.state().field_errors);
    assert!(
        h.state().session.error.is_none(),
        "{:?}",
        h.state().session.error
    );
    let want = fresh_report(&spec);
    assert_verdict_equals(&h, &want);
    assert_eq!(
        want.conditions[0].occupants[1].seat_node.as_deref(),
        Some("airframe/copilot_floor")
    );
    assert!(
        (pilot_a_v(&h, 0) - before).abs() > 1e-6 * before,
        "a fifth rotor must move the pilot's verdict"
    );
    assert!(h.query_by_label_contains("worst seat:").is_some());
    if let Some(dir) = std::env::var_os("UAM_SAVE_FRAMES") {
        for (tab, file) in [
            ("Rotor desync", "app_ui_added_desync.png"),
            ("Modes", "app_ui_added_modes.png"),
        ] {
            h.get_by_label(tab).click();
            h.run_steps(3);
            if let Ok(image) = h.render() {
                let _ = image.save(std::path::Path::new(&dir).join(file));
            }
        }
    }
    h.get_by_label("Undo").click();
    h.run_steps(3);
    h.get_by_label("Undo").click();
    h.run_steps(3);
    assert_eq!(h.state().session.spec, paper);
    assert!((pilot_a_v(&h, 0) - before).abs() <= 1e-12 * before);
}

/// Bad edits are refused inline with the validator's field path and reason, and the model keeps
/// its last valid value: a rotor moved to a node that does not exist, a flight setting naming an
/// unknown group, a stopped rotor with its own load, a seat attached to nothing.
#[test]
fn bad_rotor_edits_are_refused_with_the_field_path() {
    let mut h = harness();
    h.run_steps(2);
    let paper = h.state().session.spec.clone();
    let app = h.state_mut();
    let mut spec = app.session.spec.clone();
    let mut errors = Default::default();
    let mut drafts = Default::default();
    let mut rects = Vec::new();
    let mut texts = Default::default();
    let mut cx = uam_comfort::app::panels::PanelCtx {
        errors: &mut errors,
        drafts: &mut drafts,
        rects: &mut rects,
        texts: &mut texts,
    };
    let mut bad = spec.clone();
    if let Some(op) = bad.operation.as_mut() {
        op.rotors[0].node = "wing_left/tip".into();
    }
    assert!(!uam_comfort::app::edit::gate(
        &mut spec,
        bad,
        "rotor0_node",
        &mut cx
    ));
    let why = cx.errors.get("rotor0_node").cloned().unwrap_or_default();
    assert!(why.starts_with("operation.rotors[0].node:"), "{why}");
    let mut bad = spec.clone();
    if let Some(op) = bad.operation.as_mut() {
        op.flights[0]
            .rotors
            .push(uam_comfort::model::operation::RotorSetting {
                select: "lfit".into(),
                ..Default::default()
            });
    }
    assert!(!uam_comfort::app::edit::gate(
        &mut spec,
        bad,
        "flight0_setting0_select",
        &mut cx
    ));
    let why = cx
        .errors
        .get("flight0_setting0_select")
        .cloned()
        .unwrap_or_default();
    assert!(
        why.starts_with("operation.flights[0].rotors[0].select:"),
        "{why}"
    );
    let mut bad = spec.clone();
    if let Some(op) = bad.operation.as_mut() {
        let name = op.rotors[0].name.clone();
        op.flights[0]
            .rotors
            .push(uam_comfort::model::operation::RotorSetting {
                select: name,
                turning: Some(false),
                loads_1p: Some(uam_comfort::model::operation::HubLoads::thrust(50.0)),
                ..Default::default()
            });
    }
    assert!(!uam_comfort::app::edit::gate(
        &mut spec,
        bad,
        "flight0_setting0_turning",
        &mut cx
    ));
    let why = cx
        .errors
        .get("flight0_setting0_turning")
        .cloned()
        .unwrap_or_default();
    assert!(
        why.starts_with("operation.flights[0].rotors[0].loads_1p:") && why.contains("stopped"),
        "{why}"
    );
    // A seat whose floor is attached to nothing (its connection dropped): not connected.
    let mut bad = uam_comfort::app::edit::with_new_seat(
        &spec,
        None,
        "seat",
        "airframe/copilot_floor",
        [0.0; 3],
    );
    bad.connections.pop();
    assert!(!uam_comfort::app::edit::gate(
        &mut spec, bad, "seats", &mut cx
    ));
    let why = cx.errors.get("seats").cloned().unwrap_or_default();
    assert!(
        why.starts_with("components[4]:") && why.contains("not connected"),
        "{why}"
    );
    assert_eq!(spec, paper, "nothing refused entered the model");
}

/// Typing a node that does not exist into a rotor's node field (through the UI) is refused
/// inline with the validator's path and reason; the model keeps the rotor where it was and the
/// field keeps what was typed.
#[test]
fn typing_a_missing_rotor_node_is_refused_inline() {
    use eframe::egui::accesskit::Role;
    let mut h = harness();
    h.run_steps(2);
    let paper = h.state().session.spec.clone();
    h.get_by_label("Rotors").click_accesskit();
    h.run_steps(2);
    h.get_by_label_contains("wing_left/engine_inner —")
        .click_accesskit();
    h.run_steps(2);
    let field = h.get_by_role_and_label(Role::TextInput, "node");
    field.focus();
    h.run_steps(1);
    h.get_by_role_and_label(Role::TextInput, "node")
        .type_text("_x");
    h.run_steps(3);
    let why = h
        .state()
        .field_errors
        .get("rotor0_node")
        .cloned()
        .unwrap_or_default();
    assert!(why.starts_with("operation.rotors[0].node: "), "{why}");
    assert!(why.contains("engine_inner_x"), "{why}");
    assert_eq!(
        h.state().session.spec,
        paper,
        "the refused node did not enter the model"
    );
    assert!(
        h.query_by_label_contains("refused: operation.rotors[0].node")
            .is_some()
    );
    if let Some(dir) = std::env::var_os("UAM_SAVE_FRAMES")
        && let Ok(image) = h.render()
    {
        let _ = image.save(std::path::Path::new(&dir).join("app_ui_refused_node.png"));
    }
}

/// A rotor placed from the 3-D view: a click on the airframe's tail node picks it, "Add rotor
/// here" puts a rotor on that node, and the verdict equals a fresh core report (1e-12).
#[test]
fn a_rotor_placed_from_the_3d_view_sits_on_the_clicked_node() {
    let mut h = modes_harness();
    h.run_steps(3);
    let tail = 9; // airframe/tail in sys.nodes order (see hovering_a_node_picks_it)
    let pos = match h.state().mode_viewer.node_screen_pos(tail) {
        Some(p) => p,
        None => panic!("tail not projected"),
    };
    h.hover_at(pos);
    h.run_steps(1);
    h.event(eframe::egui::Event::PointerButton {
        pos,
        button: eframe::egui::PointerButton::Primary,
        pressed: true,
        modifiers: Default::default(),
    });
    h.event(eframe::egui::Event::PointerButton {
        pos,
        button: eframe::egui::PointerButton::Primary,
        pressed: false,
        modifiers: Default::default(),
    });
    h.run_steps(2);
    let node = h.state().mode_viewer.clicked_node().expect("a picked node");
    assert!(node.starts_with("airframe/tail"), "{node}");
    h.get_by_label("Add rotor here").click_accesskit();
    h.run_steps(3);
    let spec = h.state().session.spec.clone();
    let op = spec.operation_or_default();
    assert_eq!(op.rotors.len(), 5);
    assert_eq!(op.rotors[4].node, node);
    assert_verdict_equals(&h, &fresh_report(&spec));
}

/// The Calibrate panel: a 2.37 Hz undamped target (the paper's Table 5 seat mode) with the pilot
/// cushion stiffness free, typed in the panel, run on the worker thread ("running…" shown while
/// it runs), accepted. The edited scenario equals the core's `calibrate()` result for the same
/// targets and the panel's default bounds (a decade either side of the initial value) exactly (the same deterministic
/// code), and independently a fresh modal analysis of it has an elastic mode at 2.37 Hz (1e-9
/// relative, the core converges to ~1e-13); the verdict equals a fresh core report (1e-12).
/// Undo restores the paper's scenario.
#[test]
fn calibrating_in_the_panel_applies_the_cores_result_and_undoes() {
    use eframe::egui::accesskit::Role;
    use uam_comfort::analyses::calibration::targets::{
        ModeTarget, ParameterSpec, TargetKind, Targets,
    };
    use uam_comfort::analyses::calibration::{CalibrationOptions, calibrate};
    let path = "components[3].seat.cushion_stiffness_n_m";
    let mut h = harness();
    h.run_steps(2);
    let paper = h.state().session.spec.clone();
    let before = pilot_a_v(&h, 0);
    h.get_by_label("Calibrate").click_accesskit();
    h.run_steps(2);
    h.get_by_label("Add target").click_accesskit();
    h.run_steps(2);
    h.get_by_role_and_label(Role::TextInput, "target 1").focus();
    h.run_steps(1);
    h.get_by_role_and_label(Role::TextInput, "target 1")
        .type_text("2.37");
    h.run_steps(2);
    h.get_by_label(path).click_accesskit();
    h.run_steps(2);
    h.get_by_label("Run calibration").click_accesskit();
    h.run_steps(1);
    let t0 = std::time::Instant::now();
    let mut saw_running = false;
    while h.state().calibrate.outcome.is_none() {
        saw_running |= h.query_by_label("running…").is_some();
        assert!(
            t0.elapsed() < std::time::Duration::from_secs(300),
            "calibration did not finish"
        );
        std::thread::sleep(std::time::Duration::from_millis(50));
        h.run_steps(1);
    }
    assert!(saw_running, "no running state shown");
    h.run_steps(2);
    let k0 = 37_700.0;
    let targets = Targets {
        modes: vec![ModeTarget {
            frequency_hz: 2.37,
            kind: TargetKind::Undamped,
            label: None,
            shape: None,
            weight: None,
            symmetry: None,
            component: None,
        }],
        parameters: vec![ParameterSpec {
            path: path.to_owned(),
            min: k0 / 10.0,
            max: k0 * 10.0,
            tied: Vec::new(),
        }],
    };
    let want = calibrate(
        &serde_json::to_value(&paper).unwrap(),
        &targets,
        &CalibrationOptions::default(),
    )
    .unwrap();
    let want: uam_comfort::model::VehicleSpec = serde_json::from_value(want.scenario).unwrap();
    h.get_by_label("Accept").click_accesskit();
    h.run_steps(3);
    let spec = h.state().session.spec.clone();
    assert_eq!(spec, want, "the accepted scenario is the core's result");
    assert_ne!(spec, paper);
    let sys = assemble(&spec).expect("assembles").system;
    let modes = coupled_modes(&sys).expect("modes");
    let nearest = modes.iter().map(|m| m.frequency_hz).fold(f64::NAN, |a, f| {
        if (f - 2.37).abs() < (a - 2.37).abs() || a.is_nan() {
            f
        } else {
            a
        }
    });
    assert!(
        (nearest - 2.37).abs() <= 1e-9 * 2.37,
        "seat mode {nearest} Hz"
    );
    let after = pilot_a_v(&h, 0);
    let fresh = fresh_report(&spec).conditions[0].occupants[0].a_v_m_s2;
    assert!((after - fresh).abs() <= 1e-12 * fresh, "{after} vs {fresh}");
    assert!((after - before).abs() > 1e-3 * before, "{before} → {after}");
    h.get_by_label("Undo").click_accesskit();
    h.run_steps(3);
    assert_eq!(h.state().session.spec, paper, "undo restores the paper");
}

/// The Calibrate panel's offered parameters for the paper vehicle: each is a path the core's
/// resolver (`analyses::calibration::path`) reads on the scenario with the occupant written out
/// as `four_mass`, with the value offered; the seat, cushion, Table 3 occupant and airframe modal
/// frequency are among them, and the occupant's k1 is Table 3's 49 341.6 N/m.
#[test]
fn the_calibrate_panel_offers_paths_the_core_resolves() {
    use uam_comfort::analyses::calibration::path;
    use uam_comfort::app::calibrate::candidates;
    use uam_comfort::model::components::{FourMassSpec, OccupantSpec};
    let h = UamComfortApp::headless("none".to_owned(), false);
    let spec = h.session.spec.clone();
    let offered = candidates(&spec);
    for want in [
        "components[3].seat.seat_stiffness_n_m",
        "components[3].seat.cushion_damping_n_s_m",
        "components[3].seat.occupant.k1_n_m",
        "components[3].seat.occupant.masses_kg[3]",
        "components[3].seat.occupant.links_k_n_m[2]",
        "components[0].modal.modes[0].freq_hz",
        "components[1].beam.sections[0].ei_flap_n_m2",
    ] {
        assert!(offered.iter().any(|c| c.path == want), "{want} not offered");
    }
    let mut v = serde_json::to_value(&spec).unwrap();
    v["components"][3]["occupant"] =
        serde_json::to_value(OccupantSpec::FourMass(FourMassSpec::table3())).unwrap();
    for c in &offered {
        assert_eq!(path::get(&v, &c.path).unwrap(), c.value, "{}", c.path);
    }
    let k1 = offered
        .iter()
        .find(|c| c.path == "components[3].seat.occupant.k1_n_m")
        .unwrap();
    assert_eq!(k1.value, 49_341.6);
}
