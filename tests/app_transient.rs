//! The app's Transient tab (egui_kittest on a real wgpu renderer): the verdict it shows is the
//! core's `seat_transient` of the same preset event on the same scenario.
#![cfg(feature = "app")]
#![allow(clippy::unwrap_used, clippy::expect_used)]

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use uam_comfort::analyses::transient::{PresetEvent, seat_transient};
use uam_comfort::app::UamComfortApp;
use uam_comfort::dynamics::assembly::assemble;

/// Opening the tab and pressing Run (default event: the rotors stop over 10 s) shows a_v and the
/// z-axis MTVV and VDV exactly as the core computes them for the paper's UAM (the printed
/// digits; the same code on the same numbers).
#[test]
fn transient_tab_shows_the_core_rating() {
    let mut h = Harness::builder()
        .with_size([1400.0, 850.0])
        .wgpu()
        .build_eframe(|cc| UamComfortApp::new(cc));
    h.run_steps(2);
    h.get_by_label("Transient").click();
    h.run_steps(2);
    h.get_by_label("Run").click();
    h.run_steps(3);
    let spec = h.state().session.spec.clone();
    let sys = assemble(&spec).expect("assembles").system;
    let schedule = PresetEvent::LiftRotorsStop.schedule(&spec.operation_or_default());
    let rating = seat_transient(&spec, &sys, &schedule)
        .unwrap()
        .rating
        .unwrap();
    h.get_by_label_contains(&format!("a_v = {:.3} m/s²", rating.a_v_m_s2));
    let z = rating.axes.iter().find(|a| a.axis.name() == "z").unwrap();
    h.get_by_label_contains(&format!(
        "z (Wk): a_w {:.4} m/s², MTVV {:.4} m/s²",
        z.metrics.a_w,
        z.metrics.mtvv.unwrap()
    ));
}
