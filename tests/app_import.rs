//! The app's import dialog driven through the UI (egui_kittest on a real wgpu renderer): files
//! are dropped as the window system drops them (`RawInput::dropped_files`), grid IDs are typed
//! into the node fields, and "Apply import" replaces the paper's airframe through the undo
//! history.
#![cfg(feature = "app")]
#![allow(clippy::unwrap_used, clippy::expect_used)]

use eframe::egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use std::path::Path;
use uam_comfort::analyses::report::report;
use uam_comfort::analyses::seat_response::coupled_modes;
use uam_comfort::app::UamComfortApp;
use uam_comfort::dynamics::assembly::assemble;
use uam_comfort::import::component::{NodeRequest, Request, from_nastran, from_uff};
use uam_comfort::import::nastran::bdf::read_bulk_str;
use uam_comfort::import::nastran::f06::read_f06_str;
use uam_comfort::import::nastran::pch::read_pch_str;
use uam_comfort::import::uff::read_uff_str;

mod common;
use common::app::{drop_files, harness};

fn fixture(name: &str) -> String {
    fixture_in("nastran", name)
}

fn fixture_in(dir: &str, name: &str) -> String {
    std::fs::read_to_string(format!(
        "{}/tests/fixtures/{dir}/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

/// The paper's attachment nodes on the stick's grids (wing roots on the wing-root grids,
/// the pilot floor on fuselage grid 2); the order is the dialog's (node names sorted).
const MAPPING: [(&str, u64); 3] = [
    ("pilot_floor", 2),
    ("wing_attach_left", 11),
    ("wing_attach_right", 21),
];

fn type_mapping(h: &mut Harness<'static, UamComfortApp>) {
    for (node, grid) in MAPPING {
        h.get_by_role_and_label(Role::TextInput, node).focus();
        h.run_steps(1);
        h.get_by_role_and_label(Role::TextInput, node)
            .type_text(&grid.to_string());
        h.run_steps(1);
    }
}

/// The core's request for [`MAPPING`] on the airframe.
fn request() -> Request {
    Request {
        name: "airframe".to_owned(),
        nodes: MAPPING
            .iter()
            .map(|(n, id)| NodeRequest {
                name: (*n).to_owned(),
                id: *id,
            })
            .collect(),
        mass: None,
    }
}

fn pilot_a_v(h: &Harness<'static, UamComfortApp>) -> f64 {
    let r = h.state().report(1.0).report.expect("a report").value();
    r["conditions"][0]["occupants"][0]["a_v_m_s2"]
        .as_f64()
        .expect("a_v")
}

/// NASTRAN-95 stick (print, punch, bulk data dropped together): the dialog shows the grids and
/// modes, the typed mapping replaces the paper's airframe by exactly the component the core's
/// `from_nastran` makes of the same files and mapping (equality: the same code on the same
/// text), the report is recomputed to what the core's report gives for that scenario (1e-12
/// relative: only the component cache differs), and Undo brings the paper's model back.
#[test]
fn dropped_nastran_files_replace_the_airframe_and_undo_restores_it() {
    let mut h = harness();
    let paper = h.state().session.spec.clone();
    let before = pilot_a_v(&h);
    let paper_vertices = h.state().mode_viewer.report().vertices;
    let (f06, pch, bdf) = (
        fixture("stick.f06"),
        fixture("stick.pch"),
        fixture("stick.dat"),
    );
    drop_files(
        &mut h,
        &[
            ("stick.f06", f06.clone()),
            ("stick.pch", pch.clone()),
            ("stick.dat", bdf.clone()),
        ],
    );
    assert!(h.state().import.open, "the dialog opens on the drop");
    assert_eq!(
        h.state().import.files.len(),
        3,
        "the three files read together"
    );
    assert!(
        h.query_by_label_contains("10 grids").is_some(),
        "grids shown"
    );
    assert!(
        h.query_by_label_contains("grid point weight generator")
            .is_some(),
        "mass source shown"
    );
    type_mapping(&mut h);
    if let Some(dir) = std::env::var_os("UAM_SAVE_FRAMES")
        && let Ok(image) = h.render()
    {
        let _ = image.save(Path::new(&dir).join("app_import_dialog.png"));
    }
    h.get_by_label("Apply import").click();
    h.run_steps(3);
    assert_eq!(h.state().import.error, None);
    assert!(!h.state().import.open, "the dialog closes when applied");

    let req = request();
    let want = from_nastran(
        &read_f06_str("stick.f06", &f06).unwrap(),
        Some(&read_pch_str("stick.pch", &pch).unwrap()),
        Some(&read_bulk_str("stick.dat", &bdf).unwrap()),
        &req,
    )
    .unwrap();
    let mut spec = paper.clone();
    let slot = spec
        .components
        .iter_mut()
        .find(|c| c.name == "airframe")
        .unwrap();
    *slot = want.entry;
    assert_eq!(
        h.state().session.spec,
        spec,
        "the airframe is the core's import"
    );

    let results = h.state().session.results.as_ref().expect("results");
    assert_eq!(
        results.spec, spec,
        "the results belong to the imported model"
    );
    assert_eq!(h.state().session.error, None);
    let after = pilot_a_v(&h);
    let sys = assemble(&spec).expect("assembles").system;
    let core = report(&spec, &sys, &coupled_modes(&sys).expect("modes")).expect("report");
    let core = core.conditions[0].occupants[0].a_v_m_s2;
    assert!((after - core).abs() <= 1e-12 * core, "{after} vs {core}");
    assert!(
        (after - before).abs() > 1e-3 * before,
        "the verdict must move with the airframe: {before} → {after}"
    );

    // The 3-D view is rebuilt on the imported model: 3 airframe nodes instead of the paper's 11.
    let vertices = h.state().mode_viewer.report().vertices;
    assert!(
        vertices > 0 && vertices != paper_vertices,
        "scene {paper_vertices} → {vertices} vertices"
    );

    h.get_by_label("Undo").click();
    h.run_steps(3);
    assert_eq!(
        h.state().session.spec,
        paper,
        "undo restores the paper's airframe"
    );
    assert!((pilot_a_v(&h) - before).abs() <= 1e-12 * before);
}

/// A truncated punch file (cut before its last `-CONT-` card) dropped with its print file: the
/// dialog shows the reader's `file:line: field: reason`, "Apply import" is refused with it, and
/// the model and the undo history are unchanged; the intact punch dropped next is applied.
#[test]
fn a_truncated_punch_is_refused_and_the_model_kept() {
    let mut h = harness();
    let paper = h.state().session.spec.clone();
    let depth = h.state().session.history_depth();
    let cut: String = fixture("stick.pch")
        .lines()
        .take(378)
        .map(|l| format!("{l}\n"))
        .collect();
    drop_files(
        &mut h,
        &[("stick.f06", fixture("stick.f06")), ("stick.pch", cut)],
    );
    let why = "stick.pch:378: mode 14 grid 22 R1 R2 R3: truncated: the file ends before this grid's -CONT- card";
    assert!(
        h.query_by_label_contains(why).is_some(),
        "the reader's error is shown"
    );
    type_mapping(&mut h);
    h.get_by_label("Apply import").click();
    h.run_steps(3);
    let e = h.state().import.error.clone().unwrap_or_default();
    assert!(e.contains(why), "{e}");
    assert!(h.query_by_label_contains("not applied:").is_some());
    assert_eq!(h.state().session.spec, paper, "the model is kept");
    assert_eq!(h.state().session.history_depth(), depth);

    // The whole punch dropped into the open dialog replaces the refused one; the mapping stays.
    drop_files(&mut h, &[("stick.pch", fixture("stick.pch"))]);
    assert!(
        h.query_by_label_contains(why).is_none(),
        "the error is gone"
    );
    h.get_by_label("Apply import").click();
    h.run_steps(3);
    assert_eq!(h.state().import.error, None);
    assert_ne!(h.state().session.spec, paper, "now applied");
}

/// The universal file of the same stick (pyuff-written, mass from its mass-normalised rigid-body
/// modes): the dialog names that source, and the applied airframe is exactly `from_uff`'s.
#[test]
fn a_dropped_universal_file_replaces_the_airframe() {
    let mut h = harness();
    let paper = h.state().session.spec.clone();
    let unv = fixture_in("uff", "stick.unv");
    drop_files(&mut h, &[("stick.unv", unv.clone())]);
    assert!(
        h.query_by_label_contains("mass-normalised rigid-body modes")
            .is_some(),
        "mass source shown"
    );
    type_mapping(&mut h);
    h.get_by_label("Apply import").click();
    h.run_steps(3);
    assert_eq!(h.state().import.error, None);
    let want = from_uff(&read_uff_str("stick.unv", &unv).unwrap(), &request()).unwrap();
    let mut spec = paper;
    let slot = spec
        .components
        .iter_mut()
        .find(|c| c.name == "airframe")
        .unwrap();
    *slot = want.entry;
    assert_eq!(h.state().session.spec, spec);
    assert_eq!(h.state().session.error, None);
}

/// Mass properties typed in the dialog override the files' (as the CLI's `--mass-kg`,
/// `--cg-m`, `--inertia-kg-m2`): the applied airframe is exactly `from_nastran`'s with the same
/// override in its request (the same code on the same input), and differs from the
/// weight generator's.
#[test]
fn typed_mass_properties_override_the_files() {
    let mut h = harness();
    let paper = h.state().session.spec.clone();
    let (f06, pch, bdf) = (
        fixture("stick.f06"),
        fixture("stick.pch"),
        fixture("stick.dat"),
    );
    drop_files(
        &mut h,
        &[
            ("stick.f06", f06.clone()),
            ("stick.pch", pch.clone()),
            ("stick.dat", bdf.clone()),
        ],
    );
    h.get_by_label("override the mass properties").click();
    h.run_steps(2);
    let typed: [(&str, &str); 6] = [
        ("mass, kg", "1200"),
        ("CG x, m", "3.9"),
        ("CG z, m", "0.25"),
        ("Ixx, kg m²", "2500"),
        ("Iyy, kg m²", "6000"),
        ("Izz, kg m²", "8000"),
    ];
    for (label, value) in typed {
        h.get_by_role_and_label(Role::TextInput, label).focus();
        h.run_steps(1);
        h.get_by_role_and_label(Role::TextInput, label)
            .type_text(value);
        h.run_steps(1);
    }
    type_mapping(&mut h);
    h.get_by_label("Apply import").click();
    h.run_steps(3);
    assert_eq!(h.state().import.error, None);
    let mut req = request();
    req.mass = Some(uam_comfort::import::MassProperties {
        mass_kg: 1200.0,
        cg_m: [3.9, 0.0, 0.25],
        inertia_kg_m2: [[2500.0, 0.0, 0.0], [0.0, 6000.0, 0.0], [0.0, 0.0, 8000.0]],
    });
    let want = from_nastran(
        &read_f06_str("stick.f06", &f06).unwrap(),
        Some(&read_pch_str("stick.pch", &pch).unwrap()),
        Some(&read_bulk_str("stick.dat", &bdf).unwrap()),
        &req,
    )
    .unwrap();
    let mut spec = paper;
    let slot = spec
        .components
        .iter_mut()
        .find(|c| c.name == "airframe")
        .unwrap();
    *slot = want.entry;
    assert_eq!(
        h.state().session.spec,
        spec,
        "the core's import with the override"
    );
    let uam_comfort::model::ComponentSpec::Modal(m) = &spec.components[0].model else {
        panic!("modal airframe")
    };
    assert_eq!(m.mass_kg, 1200.0);
}

/// A mass override that is not a number is refused with the field named; the model is kept.
#[test]
fn a_bad_mass_override_is_refused_naming_the_field() {
    let mut h = harness();
    let paper = h.state().session.spec.clone();
    drop_files(&mut h, &[("stick.unv", fixture_in("uff", "stick.unv"))]);
    h.get_by_label("override the mass properties").click();
    h.run_steps(2);
    h.get_by_role_and_label(Role::TextInput, "mass, kg").focus();
    h.run_steps(1);
    h.get_by_role_and_label(Role::TextInput, "mass, kg")
        .type_text("12OO");
    h.run_steps(1);
    type_mapping(&mut h);
    h.get_by_label("Apply import").click();
    h.run_steps(3);
    let e = h.state().import.error.clone().unwrap_or_default();
    assert!(e.contains("mass override mass, kg: '12OO'"), "{e}");
    assert_eq!(h.state().session.spec, paper);
}

/// "Add a new component" offers the node names of any component of the scenario ("node names
/// of"): choosing the left wing lists its beam nodes to map.
#[test]
fn add_offers_the_node_names_of_every_component() {
    let mut h = harness();
    drop_files(&mut h, &[("stick.unv", fixture_in("uff", "stick.unv"))]);
    h.get_by_label("add a new component").click();
    h.run_steps(2);
    assert!(
        h.query_by_role_and_label(Role::TextInput, "pilot_floor")
            .is_some(),
        "the airframe's names by default"
    );
    h.get_by_role_and_label(Role::ComboBox, "node names of")
        .click();
    h.run_steps(2);
    let items = h.query_all_by_label("wing_left").collect::<Vec<_>>();
    items.last().expect("the wing in the list").click();
    h.run_steps(3);
    assert_eq!(h.state().import.names_from.as_deref(), Some("wing_left"));
    assert!(
        h.query_by_role_and_label(Role::TextInput, "engine_inner")
            .is_some(),
        "the wing's nodes offered"
    );
    assert!(
        h.query_by_role_and_label(Role::TextInput, "pilot_floor")
            .is_none()
    );
}

/// FE matrices dropped together (scipy MatrixMarket K and M of the free-free beam, its DOF
/// map and grid CSVs): the dialog lists them, the typed grids become the boundary of the
/// sparse Craig-Bampton reduction, and the airframe is replaced by exactly the superelement
/// the core's `matrix_component` makes of the same files, grids and mode count; the scenario
/// computes.
#[test]
fn dropped_matrix_files_replace_the_airframe_by_a_superelement() {
    use uam_comfort::import::matrix_component::{MatrixComponentRequest, matrix_component};
    use uam_comfort::import::matrix_files::{
        read_dof_map, read_grid_positions, read_matrix_market,
    };
    let mut h = harness();
    let paper = h.state().session.spec.clone();
    let m = |n: &str| fixture_in("matrices", n);
    let (k, mm, dofs, grids) = (
        m("beam_k.mtx"),
        m("beam_m.mtx"),
        m("beam_dofs.csv"),
        m("beam_grids.csv"),
    );
    drop_files(
        &mut h,
        &[
            ("beam_k.mtx", k.clone()),
            ("beam_m.mtx", mm.clone()),
            ("beam_dofs.csv", dofs.clone()),
            ("beam_grids.csv", grids.clone()),
        ],
    );
    assert!(h.state().import.open);
    assert!(
        h.query_by_label_contains("beam_k.mtx: stiffness 66 × 66")
            .is_some()
    );
    assert!(
        h.query_by_label_contains("DOF map, 66 rows, 11 grids")
            .is_some()
    );
    // A superelement's mass is its matrix's: no override is offered (nor silently ignored).
    assert!(
        h.query_by_label("override the mass properties").is_none()
            && h.query_by_label_contains("mass properties: from the mass matrix")
                .is_some()
    );
    let boundary: [(&str, u64); 3] = [
        ("pilot_floor", 106),
        ("wing_attach_left", 101),
        ("wing_attach_right", 111),
    ];
    for (node, grid) in boundary {
        h.get_by_role_and_label(Role::TextInput, node).focus();
        h.run_steps(1);
        h.get_by_role_and_label(Role::TextInput, node)
            .type_text(&grid.to_string());
        h.run_steps(1);
    }
    h.get_by_role_and_label(Role::TextInput, "fixed-interface modes")
        .focus();
    h.run_steps(1);
    h.get_by_role_and_label(Role::TextInput, "fixed-interface modes")
        .type_text("12");
    h.run_steps(1);
    h.get_by_label("Apply import").click();
    h.run_steps(3);
    assert_eq!(h.state().import.error, None);
    assert_eq!(h.state().session.error, None, "the scenario computes");
    let names: Vec<(String, u64)> = boundary
        .iter()
        .map(|(n, g)| ((*n).to_owned(), *g))
        .collect();
    let want = matrix_component(&MatrixComponentRequest {
        name: "airframe",
        stiffness: &read_matrix_market("beam_k.mtx", &k).unwrap().matrix,
        mass: &read_matrix_market("beam_m.mtx", &mm).unwrap().matrix,
        dofs: &read_dof_map("beam_dofs.csv", &dofs).unwrap(),
        boundary: &names,
        positions_m: &read_grid_positions("beam_grids.csv", &grids).unwrap(),
        modes: 12,
    })
    .unwrap();
    let mut spec = paper;
    let slot = spec
        .components
        .iter_mut()
        .find(|c| c.name == "airframe")
        .unwrap();
    *slot = want.entry;
    assert_eq!(h.state().session.spec, spec, "the core's superelement");
}
