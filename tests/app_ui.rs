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

fn pilot_a_v(h: &Harness<'static, UamComfortApp>, flight: usize) -> f64 {
    let r = h.state().report(1.0).report.expect("a report");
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
/// from the view's background (the ribbon is drawn by our own pipeline, not by egui).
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
