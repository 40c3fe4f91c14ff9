//! The app's Transient tab (egui_kittest on a real wgpu renderer): the verdict it shows is the
//! core's `seat_transient` of the same preset event on the same scenario.
#![cfg(feature = "app")]
#![allow(clippy::unwrap_used, clippy::expect_used)]

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use uam_comfort::analyses::transient::{PresetEvent, seat_transient};
use uam_comfort::app::UamComfortApp;
use uam_comfort::dynamics::assembly::assemble;

mod common;
use common::app::{drop_files, harness};

/// Steps the app until a label containing `text` shows (a run goes on a worker thread).
fn wait_for(h: &mut Harness<'static, UamComfortApp>, text: &str) {
    let t0 = std::time::Instant::now();
    while h.query_by_label_contains(text).is_none() {
        if t0.elapsed() > std::time::Duration::from_secs(60) {
            let head: String = text.chars().take(6).collect();
            let near: Vec<String> = h
                .query_all_by_label_contains(&head)
                .filter_map(|n| n.accesskit_node().value().or(n.accesskit_node().label()))
                .collect();
            panic!("'{text}' never showed; labels with '{head}': {near:?}");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
        h.run_steps(1);
    }
}

/// Opens the Transient tab, presses Run with the default event (the lift rotors stop over 10 s)
/// and waits for its verdict; returns the harness, the scenario and its system.
fn run_rotor_stop() -> (
    Harness<'static, UamComfortApp>,
    uam_comfort::model::VehicleSpec,
    uam_comfort::dynamics::SecondOrderSystem,
) {
    let mut h = harness();
    h.get_by_label("Transient").click();
    h.run_steps(2);
    h.get_by_label("Run").click();
    // The verdict panel shows the steady a_v too: wait for the transient's own line.
    wait_for(&mut h, "lift rotors stop over 10 s at ");
    let spec = h.state().session.spec.clone();
    let sys = assemble(&spec).expect("assembles").system;
    (h, spec, sys)
}

/// Opening the tab and pressing Run (default event: the rotors stop over 10 s) shows a_v and the
/// z-axis MTVV and VDV exactly as the core computes them for the paper's UAM (the printed
/// digits; the same code on the same numbers).
#[test]
fn transient_tab_shows_the_core_rating() {
    let (h, spec, sys) = run_rotor_stop();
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
    // The results hook publishes the run (what the browser test reads): the schedule in the
    // CLI's format and the rating, the same numbers.
    let st = uam_comfort::app::hook::with_marks(h.state().report(1.0), &h.ctx);
    let tr = &st.panels["transient"];
    assert_eq!(tr["schedule"], serde_json::to_value(&schedule).unwrap());
    assert_eq!(tr["rating"]["a_v"].as_f64(), Some(rating.a_v_m_s2));
    assert_eq!(tr["rating"]["axes"]["z"]["mtvv"].as_f64(), z.metrics.mtvv);
}

/// "Replay in the 3-D view" after a run: the Modes tab shows the transient's replay, playing,
/// with the frames the core records for the same event (30 per second of record) and its
/// largest translation about the mean axes (the viewer's scale; the same code on the same
/// numbers, so equal to 1e-12); switching the rigid-body motion on shows the whole motion's.
/// An edit of the scenario afterwards drops the replay (its frames belong to the old model).
#[test]
fn replay_after_a_run_plays_the_motion_in_the_3d_view() {
    use uam_comfort::analyses::transient::SeatTransientJob;
    use uam_comfort::dynamics::modes::{ModeKind, ModeOptions, modal_analysis};
    let (mut h, spec, sys) = run_rotor_stop();
    h.get_by_label("Replay in the 3-D view").click();
    h.run_steps(3);
    assert_eq!(h.state().tab, uam_comfort::app::Tab::Modes);
    let view = h.state().mode_viewer.report();
    assert_eq!(view.kind, uam_comfort::app::view::ShapeKind::Replay);
    assert!(view.playing);

    let rigid: Vec<Vec<f64>> = modal_analysis(&sys, &ModeOptions::default())
        .unwrap()
        .modes
        .into_iter()
        .filter(|m| m.kind == ModeKind::RigidBody)
        .map(|m| m.shape)
        .collect();
    let schedule = PresetEvent::LiftRotorsStop.schedule(&spec.operation_or_default());
    let mut job = SeatTransientJob::schedule(&spec, &sys, &schedule).unwrap();
    job.record_motion(&sys, &rigid, 30.0).unwrap();
    while job.advance(usize::MAX).unwrap() {}
    let replay = job.finish().motion.unwrap();
    assert_eq!(view.replay_frames, Some(replay.frames.len()));
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    let about_mean_axes = replay.max_translation_m(false);
    assert!(
        close(view.max_amplitude, about_mean_axes),
        "{} vs {about_mean_axes}",
        view.max_amplitude
    );
    let t_first = view.replay_time_s.unwrap();
    for _ in 0..20 {
        std::thread::sleep(std::time::Duration::from_millis(20));
        h.run_steps(1);
    }
    let t_later = h.state().mode_viewer.report().replay_time_s.unwrap();
    assert!(t_later > t_first, "replay time {t_first} → {t_later}");

    h.get_by_label("rigid-body motion").click();
    h.run_steps(2);
    let view = h.state().mode_viewer.report();
    assert_eq!(view.replay_with_rigid, Some(true));
    let whole = replay.max_translation_m(true);
    assert!(whole > about_mean_axes);
    assert!(
        close(view.max_amplitude, whole),
        "{} vs {whole}",
        view.max_amplitude
    );

    // An edit: the viewer gets the new model and lets the replay go.
    h.state_mut().session.spec.title.push_str(" (edited)");
    for _ in 0..200 {
        h.run_steps(1);
        if h.state().mode_viewer.report().replay_frames.is_none() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let view = h.state().mode_viewer.report();
    assert_eq!(view.replay_frames, None);
    assert_eq!(view.kind, uam_comfort::app::view::ShapeKind::Undamped);
}

/// Asserts that at least one label holds `text` (the status line and the panel may both).
fn shows(h: &Harness<'static, UamComfortApp>, text: &str) {
    assert!(
        h.query_all_by_label_contains(text).next().is_some(),
        "no label holds '{text}'"
    );
}

fn drop_file(h: &mut Harness<'static, UamComfortApp>, name: &str, text: &str) {
    drop_files(h, &[(name, text.to_owned())]);
}

/// Files dropped on the Transient tab run through the CLI's readers: a load record (CSV
/// `t,<input>`) gives the core's `seat_transient_record` verdict (a_v and the z line, the printed
/// digits), a load PSD (CSV `f,<input>`) the core's `seat_random` a_v, and a floor acceleration
/// on a scenario without a base is refused with the reason, the app still running.
#[test]
fn dropped_load_files_run_in_the_transient_tab() {
    use uam_comfort::analyses::load_csv::read_psd_csv;
    use uam_comfort::analyses::random_response::seat_random;
    use uam_comfort::analyses::transient::{
        load_record_inputs, scenario_inputs, seat_transient_record,
    };
    let mut h = harness();
    h.get_by_label("Transient").click();
    h.run_steps(2);
    let mut loads = String::from("t,wing_left/engine_inner/fz\n");
    for k in 0..801 {
        let t = f64::from(k) / 200.0;
        loads.push_str(&format!(
            "{t},{}\n",
            100.0 * (2.0 * std::f64::consts::PI * 8.0 * t).sin()
        ));
    }
    drop_file(&mut h, "hub.csv", &loads);
    h.get_by_label("Run").click();
    wait_for(&mut h, "load record hub.csv at");
    let spec = h.state().session.spec.clone();
    let sys = assemble(&spec).expect("assembles").system;
    let rec = load_record_inputs(&spec, &sys, &loads).unwrap();
    let rating = seat_transient_record(&spec, &sys, &rec)
        .unwrap()
        .rating
        .unwrap();
    h.get_by_label_contains("load record hub.csv at pilot/seat_pad");
    h.get_by_label_contains(&format!("a_v = {:.3} m/s²", rating.a_v_m_s2));
    let z = rating.axes.iter().find(|a| a.axis.name() == "z").unwrap();
    h.get_by_label_contains(&format!("z (Wk): a_w {:.4} m/s²", z.metrics.a_w));

    let mut psd = String::from("f,wing_left/engine_inner/fz\n");
    for k in 1..=800 {
        psd.push_str(&format!("{},100\n", f64::from(k) * 0.05));
    }
    drop_file(&mut h, "psd.csv", &psd);
    h.get_by_label("Run").click();
    wait_for(&mut h, "stationary random response");
    let (inputs, names) = scenario_inputs(&spec, &sys).unwrap();
    let table = read_psd_csv(psd.as_bytes(), &names).unwrap();
    let r = seat_random(&spec, &sys, &inputs, &table).unwrap();
    h.get_by_label_contains(&format!(
        "stationary random response, a_v = {:.3} m/s²",
        r.a_v_m_s2
    ));

    let floor: String = std::iter::once("t,az\n".to_owned())
        .chain((0..200).map(|k| format!("{},{}\n", f64::from(k) / 100.0, k % 3)))
        .collect();
    drop_file(&mut h, "floor.csv", &floor);
    h.get_by_label("Run").click();
    wait_for(&mut h, "floor.csv: the scenario has no base (`bases`)");
    h.get_by_label_contains("floor.csv: the scenario has no base");
}

/// The Calibrate panel's universal-file switch: a dropped `.unv` with dataset-55 test modes
/// becomes the target rows (five modes of the seat-rig fixture, mapped onto the paper's pilot
/// seat nodes) instead of opening the import dialog; an incomplete node map is refused naming
/// the file, line and node.
#[test]
fn a_dropped_universal_file_gives_calibration_targets() {
    use eframe::egui::accesskit::Role;
    let mut h = harness();
    h.get_by_label("Calibrate").click_accesskit();
    h.run_steps(2);
    h.get_by_label("Dropped .unv/.uff files give test modes (dataset 55), not a component")
        .click_accesskit();
    h.run_steps(2);
    let gvt = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/calibration/seat-rig-gvt.unv"
    ))
    .unwrap();
    h.get_by_role_and_label(Role::MultilineTextInput, "Node map")
        .focus();
    h.run_steps(1);
    h.get_by_role_and_label(Role::MultilineTextInput, "Node map")
        .type_text("pilot/seat=1\npilot/pelvis=2\npilot/viscera=3\npilot/chest=4");
    h.run_steps(2);
    drop_file(&mut h, "gvt.unv", &gvt);
    assert!(!h.state().import.open, "the import dialog must not open");
    shows(
        &h,
        "gvt.unv:39: dataset 55 mode 1 node 5: file node 5 is not mapped",
    );
    h.get_by_role_and_label(Role::MultilineTextInput, "Node map")
        .focus();
    h.run_steps(1);
    h.get_by_role_and_label(Role::MultilineTextInput, "Node map")
        .type_text("\npilot/head=5");
    h.run_steps(2);
    h.get_by_label("Re-read gvt.unv with this map")
        .click_accesskit();
    h.run_steps(2);
    shows(&h, "gvt.unv: 5 test mode(s) as targets");
    h.get_by_role_and_label(Role::TextInput, "target 5");
}

/// Run shows a progress bar and Cancel while the worker simulates (the UI keeps running), and
/// Cancel stops it at once: the note says so, the last result (the gust's) stays on screen, and
/// Run is enabled again. The cancelled run is a 600 s load record at 1 kHz on the paper's UAM
/// (6e5 samples), far longer than the few frames between Run and Cancel.
#[test]
fn cancel_stops_a_run_and_keeps_the_last_result() {
    use eframe::egui::accesskit::Role;
    let mut h = harness();
    h.get_by_label("Transient").click();
    h.run_steps(2);
    // The gust event first: its result must survive the cancelled run.
    h.get_by_role_and_label(Role::ComboBox, "Event:").click();
    h.run_steps(2);
    h.get_by_label("1 − cos gust at a hub").click();
    h.run_steps(2);
    h.get_by_label("Run").click();
    wait_for(&mut h, "1 − cos gust at a hub at pilot/seat_pad");
    let mut loads = String::from("t,wing_left/engine_inner/fz\n");
    for k in 0..600_001 {
        loads.push_str(&format!("{},{}\n", f64::from(k) / 1000.0, (k % 7) as f64));
    }
    drop_file(&mut h, "long.csv", &loads);
    h.get_by_label("Run").click();
    wait_for(&mut h, "simulating…");
    h.get_by_label("Cancel").click();
    h.run_steps(2);
    h.get_by_label_contains("cancelled; the last result is kept");
    h.get_by_label_contains("1 − cos gust at a hub at pilot/seat_pad");
    assert!(h.query_by_label_contains("simulating…").is_none());
    assert!(h.query_by_label("Cancel").is_none());
}
