//! Parameter panels: every field with its unit, a slider plus numeric entry, and a reset to the
//! preset's value. A value the physics cannot take (non-finite, negative mass or stiffness…) is
//! refused inline with the reason and never reaches the model.

use super::help;
use crate::model::components::{
    BeamSpec, CushionTopology, DampingSpec, FourMassSpec, OccupantSpec, SeatSpec, SectionSpec,
};
use crate::model::operation::{Contact, OperationSpec};
use crate::model::{ComponentSpec, VehicleSpec};
use eframe::egui;
use nalgebra::Point3;
use std::collections::BTreeMap;

/// Refusals of the current frame's fields: field id → reason.
pub type FieldErrors = BTreeMap<String, String>;

/// What a field accepts: the validator's rules ([`crate::model::validate::Rule`]); seat fields
/// take theirs from [`seat_rule`], so the editor refuses exactly what a scenario file may not hold.
pub use crate::model::validate::Rule as Accept;
use crate::model::validate::seat_rule;

/// One numeric field.
pub struct Field<'a> {
    /// Stable id (also the name of its published rectangle, `field_<id>`).
    pub id: String,
    /// Label.
    pub label: &'a str,
    /// Unit shown after the number.
    pub unit: &'a str,
    /// Slider range.
    pub range: (f64, f64),
    /// Logarithmic slider.
    pub log: bool,
    /// What the model accepts (the numeric entry may go beyond the slider range).
    pub accept: Accept,
    /// The preset's value, for the reset button.
    pub baseline: Option<f64>,
}

/// Context shared by the fields of one frame.
pub struct PanelCtx<'a> {
    /// Refusals.
    pub errors: &'a mut FieldErrors,
    /// Drafts of refused entries, so that the user sees what was typed: id → text value.
    pub drafts: &'a mut BTreeMap<String, f64>,
    /// Widget rectangles for the results hook.
    pub rects: &'a mut Vec<(String, egui::Rect)>,
    /// Drafts of refused text entries: id → what was typed.
    pub texts: &'a mut BTreeMap<String, String>,
}

/// Draws `field` editing `value`; returns true when the model value changed.
pub fn number(ui: &mut egui::Ui, cx: &mut PanelCtx<'_>, field: Field<'_>, value: &mut f64) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        let error = cx.errors.get(&field.id).cloned();
        let label = egui::RichText::new(field.label);
        let label_id = ui
            .label(if error.is_some() {
                label.color(ui.visuals().error_fg_color)
            } else {
                label
            })
            .id;
        let mut slider_v = *value;
        let slider = ui
            .add(
                egui::Slider::new(&mut slider_v, field.range.0..=field.range.1)
                    .logarithmic(field.log)
                    .show_value(false),
            )
            .labelled_by(label_id);
        if slider.changed() && slider_v != *value {
            *value = slider_v;
            cx.errors.remove(&field.id);
            cx.drafts.remove(&field.id);
            changed = true;
        }
        let mut typed = cx.drafts.get(&field.id).copied().unwrap_or(*value);
        let speed = if field.log {
            (typed.abs() * 0.005).max(1e-6)
        } else {
            (field.range.1 - field.range.0) / 500.0
        };
        let entry = ui
            .add(
                egui::DragValue::new(&mut typed)
                    .speed(speed)
                    .max_decimals(6)
                    .suffix(format!(" {}", field.unit)),
            )
            .labelled_by(label_id);
        cx.rects.push((format!("field_{}", field.id), entry.rect));
        if entry.changed() {
            match field.accept.check(typed) {
                Ok(()) => {
                    *value = typed;
                    cx.errors.remove(&field.id);
                    cx.drafts.remove(&field.id);
                    changed = true;
                }
                Err(reason) => {
                    cx.errors.insert(field.id.clone(), reason);
                    cx.drafts.insert(field.id.clone(), typed);
                }
            }
        }
        if let Some(b) = field.baseline
            && b != *value
        {
            let reset = ui
                .small_button("reset")
                .on_hover_text(format!("reset to the preset's {b} {}", field.unit));
            if reset.clicked() {
                *value = b;
                cx.errors.remove(&field.id);
                cx.drafts.remove(&field.id);
                changed = true;
            }
        }
    });
    if let Some(reason) = cx.errors.get(&field.id) {
        ui.colored_label(
            ui.visuals().error_fg_color,
            format!("refused: {reason} (the model keeps {})", value),
        );
    }
    changed
}

fn seat_mut<'s>(spec: &'s mut VehicleSpec, name: &str) -> Option<&'s mut SeatSpec> {
    spec.component_mut(name)?.as_seat_mut()
}

fn beam_mut<'s>(spec: &'s mut VehicleSpec, name: &str) -> Option<&'s mut BeamSpec> {
    spec.component_mut(name)?.as_beam_mut()
}

fn beam_ref<'s>(spec: &'s VehicleSpec, name: &str) -> Option<&'s BeamSpec> {
    spec.component(name)?.as_beam()
}

/// Seat, cushion and occupant of the seat component `name`.
pub fn seat_panel(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    spec: &mut VehicleSpec,
    baseline: &VehicleSpec,
    name: &str,
) {
    let base = baseline.seat(name).cloned();
    let Some(seat) = seat_mut(spec, name) else {
        ui.label(format!("no seat component '{name}'"));
        return;
    };
    egui::CollapsingHeader::new(format!("Occupant ({name})"))
        .default_open(true)
        .show(ui, |ui| occupant_ui(ui, cx, seat, name));
    egui::CollapsingHeader::new("Seat")
        .default_open(true)
        .show(ui, |ui| {
            help::button(ui, help::Topic::Seat);
            seat_params_ui(ui, cx, seat, base.as_ref(), &SEAT_PARAMS);
        });
    egui::CollapsingHeader::new("Cushion")
        .default_open(true)
        .show(ui, |ui| {
            help::button(ui, help::Topic::Cushion);
            seat_params_ui(ui, cx, seat, base.as_ref(), &CUSHION_PARAMS);
            cushion_topology_ui(ui, cx, seat);
        });
}

/// The occupant model picker, and the fields of the chosen model.
fn occupant_ui(ui: &mut egui::Ui, cx: &mut PanelCtx<'_>, seat: &mut SeatSpec, name: &str) {
    help::button(ui, help::Topic::Occupant);
    let current = match seat.occupant {
        OccupantSpec::WanSchimmels => 0,
        OccupantSpec::BoileauRakheja => 1,
        OccupantSpec::Rigid { .. } => 2,
        OccupantSpec::FourMass(_) => 3,
    };
    let mut choice = current;
    let combo = egui::ComboBox::new(format!("occupant_model_{name}"), "model")
        .selected_text(
            [
                "Wan-Schimmels (paper)",
                "Boileau-Rakheja",
                "rigid mass",
                "Wan-Schimmels, edited",
            ][current],
        )
        .show_ui(ui, |ui| {
            ui.selectable_value(&mut choice, 0, "Wan-Schimmels (paper, Table 3)");
            ui.selectable_value(&mut choice, 1, "Boileau-Rakheja (unverified values)");
            ui.selectable_value(&mut choice, 2, "rigid mass (Fig. 8 comparison)");
            ui.selectable_value(&mut choice, 3, "Wan-Schimmels, edit Table 3");
        });
    cx.rects
        .push(("occupant_model".to_owned(), combo.response.rect));
    if choice != current {
        seat.occupant = match choice {
            0 => OccupantSpec::WanSchimmels,
            1 => OccupantSpec::BoileauRakheja,
            2 => OccupantSpec::Rigid { mass_kg: 75.0 },
            _ => OccupantSpec::FourMass(FourMassSpec::table3()),
        };
    }
    if let OccupantSpec::FourMass(fm) = &mut seat.occupant {
        four_mass_ui(ui, cx, fm);
    }
    if let OccupantSpec::Rigid { mass_kg } = &mut seat.occupant {
        number(
            ui,
            cx,
            Field {
                id: "occupant_mass_kg".into(),
                label: "mass",
                unit: "kg",
                range: (20.0, 150.0),
                log: false,
                accept: seat_rule("occupant.mass_kg"),
                baseline: None,
            },
            mass_kg,
        );
    } else {
        ui.small("Segment masses, springs and dampers: paper Table 3 (fixed in this build).");
    }
}

/// A logarithmic field of the four-mass occupant at validator path `occupant.<path>`, reset to
/// the paper's Table 3 value `table3`.
#[allow(clippy::too_many_arguments)]
fn occupant_number(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    id: String,
    label: &str,
    unit: &str,
    range: (f64, f64),
    path: &str,
    table3: f64,
    value: &mut f64,
) {
    number(
        ui,
        cx,
        Field {
            id,
            label,
            unit,
            range,
            log: true,
            accept: seat_rule(&format!("occupant.{path}")),
            baseline: Some(table3),
        },
        value,
    );
}

/// The edited Wan-Schimmels occupant: segment masses, contact spring and damper, link springs and
/// dampers, each reset to Table 3.
fn four_mass_ui(ui: &mut egui::Ui, cx: &mut PanelCtx<'_>, fm: &mut FourMassSpec) {
    let t3 = FourMassSpec::table3();
    for (i, part) in ["pelvis", "viscera", "chest", "head"].iter().enumerate() {
        let (label, path) = (format!("{part} mass"), format!("masses_kg[{i}]"));
        let id = format!("occupant_mass{i}_kg");
        let range = (0.5, 100.0);
        occupant_number(
            ui,
            cx,
            id,
            &label,
            "kg",
            range,
            &path,
            t3.masses_kg[i],
            &mut fm.masses_kg[i],
        );
    }
    let (k_range, c_range) = ((1e3, 1e6), (1.0, 1e4));
    let id = "occupant_k1_n_m".to_owned();
    occupant_number(
        ui,
        cx,
        id,
        "contact k1",
        "N/m",
        k_range,
        "k1_n_m",
        t3.k1_n_m,
        &mut fm.k1_n_m,
    );
    let id = "occupant_c1_n_s_m".to_owned();
    occupant_number(
        ui,
        cx,
        id,
        "contact c1",
        "N s/m",
        c_range,
        "c1_n_s_m",
        t3.c1_n_s_m,
        &mut fm.c1_n_s_m,
    );
    let links = [
        "pelvis-viscera",
        "viscera-chest",
        "chest-head",
        "pelvis-chest",
    ];
    for (i, link) in links.iter().enumerate() {
        let (label, path) = (format!("{link} k"), format!("links_k_n_m[{i}]"));
        let id = format!("occupant_link{i}_k_n_m");
        let (want, value) = (t3.links_k_n_m[i], &mut fm.links_k_n_m[i]);
        occupant_number(ui, cx, id, &label, "N/m", k_range, &path, want, value);
        let (label, path) = (format!("{link} c"), format!("links_c_n_s_m[{i}]"));
        let id = format!("occupant_link{i}_c_n_s_m");
        let (want, value) = (t3.links_c_n_s_m[i], &mut fm.links_c_n_s_m[i]);
        occupant_number(ui, cx, id, &label, "N s/m", c_range, &path, want, value);
    }
}

/// A seat or cushion parameter: its field id (also its validator path), label, unit, slider
/// range and where it lives in the seat.
struct SeatParam {
    id: &'static str,
    label: &'static str,
    unit: &'static str,
    range: (f64, f64),
    value: fn(&mut SeatSpec) -> &mut f64,
}

/// The seat's fields.
const SEAT_PARAMS: [SeatParam; 3] = [
    SeatParam {
        id: "seat_mass_kg",
        label: "mass",
        unit: "kg",
        range: (1.0, 60.0),
        value: |s| &mut s.seat_mass_kg,
    },
    SeatParam {
        id: "seat_stiffness_n_m",
        label: "stiffness",
        unit: "N/m",
        range: (2e3, 1e6),
        value: |s| &mut s.seat_stiffness_n_m,
    },
    SeatParam {
        id: "seat_damping_n_s_m",
        label: "damping",
        unit: "N s/m",
        range: (10.0, 1e4),
        value: |s| &mut s.seat_damping_n_s_m,
    },
];

/// The cushion's fields.
const CUSHION_PARAMS: [SeatParam; 2] = [
    SeatParam {
        id: "cushion_stiffness_n_m",
        label: "stiffness",
        unit: "N/m",
        range: (2e3, 1e6),
        value: |s| &mut s.cushion_stiffness_n_m,
    },
    SeatParam {
        id: "cushion_damping_n_s_m",
        label: "damping",
        unit: "N s/m",
        range: (1.0, 1e4),
        value: |s| &mut s.cushion_damping_n_s_m,
    },
];

/// Logarithmic fields for `params` of `seat`, each reset to its value in `base`.
fn seat_params_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    seat: &mut SeatSpec,
    base: Option<&SeatSpec>,
    params: &[SeatParam],
) {
    for p in params {
        let baseline = base.map(|b| *(p.value)(&mut b.clone()));
        number(
            ui,
            cx,
            Field {
                id: p.id.into(),
                label: p.label,
                unit: p.unit,
                range: p.range,
                log: true,
                accept: seat_rule(p.id),
                baseline,
            },
            (p.value)(seat),
        );
    }
}

/// The cushion topology: in series with the seat, replacing the occupant's contact, in parallel.
fn cushion_topology_ui(ui: &mut egui::Ui, cx: &mut PanelCtx<'_>, seat: &mut SeatSpec) {
    ui.horizontal(|ui| {
        ui.label("topology");
        for (t, label) in [
            (CushionTopology::Series, "series"),
            (CushionTopology::Replace, "replace"),
            (CushionTopology::Parallel, "parallel"),
        ] {
            let r = ui.selectable_value(&mut seat.cushion_topology, t, label);
            cx.rects.push((format!("topology_{label}"), r.rect));
        }
    });
}

/// The analysis settings (frequency range and points, exposure, contact).
pub fn analysis_panel(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    spec: &mut VehicleSpec,
    baseline: &VehicleSpec,
) {
    let base_op = baseline.operation_or_default();
    let mut op: OperationSpec = spec.operation_or_default();
    let mut changed = false;
    let a = &mut op.analysis;
    let ba = &base_op.analysis;
    changed |= number(
        ui,
        cx,
        Field {
            id: "freq_min_hz".into(),
            label: "from",
            unit: "Hz",
            range: (0.1, 10.0),
            log: true,
            accept: Accept::Within(0.01, 100.0),
            baseline: Some(ba.freq_min_hz),
        },
        &mut a.freq_min_hz,
    );
    changed |= number(
        ui,
        cx,
        Field {
            id: "freq_max_hz".into(),
            label: "to",
            unit: "Hz",
            range: (10.0, 400.0),
            log: true,
            accept: Accept::Within(1.0, 1000.0),
            baseline: Some(ba.freq_max_hz),
        },
        &mut a.freq_max_hz,
    );
    let mut points = a.points as f64;
    if number(
        ui,
        cx,
        Field {
            id: "points".into(),
            label: "points",
            unit: "",
            range: (50.0, 4000.0),
            log: true,
            accept: Accept::Within(2.0, 20_000.0),
            baseline: Some(ba.points as f64),
        },
        &mut points,
    ) {
        a.points = points.round() as usize;
        changed = true;
    }
    changed |= number(
        ui,
        cx,
        Field {
            id: "exposure_s".into(),
            label: "exposure",
            unit: "s",
            range: (60.0, 8.0 * 3600.0),
            log: true,
            accept: Accept::Positive,
            baseline: Some(ba.exposure_s),
        },
        &mut a.exposure_s,
    );
    ui.horizontal(|ui| {
        ui.label("rated at");
        for (c, label) in [(Contact::SeatPad, "seat pad"), (Contact::Floor, "floor")] {
            if ui.selectable_value(&mut a.contact, c, label).changed() {
                changed = true;
            }
        }
    });
    if a.freq_max_hz <= a.freq_min_hz {
        cx.errors.insert(
            "freq_max_hz".into(),
            format!("must be above the lowest frequency ({} Hz)", a.freq_min_hz),
        );
        return;
    }
    if changed {
        spec.operation = Some(op);
    }
}

/// Wings (section properties, both wings alike) and airframe modal damping.
pub fn structure_panel(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    spec: &mut VehicleSpec,
    baseline: &VehicleSpec,
) {
    help::button(ui, help::Topic::Structure);
    let wings: Vec<String> = spec
        .components
        .iter()
        .filter(|c| matches!(c.model, ComponentSpec::Beam(_)))
        .map(|c| c.name.clone())
        .collect();
    if let Some(first) = wings.first() {
        let base = beam_ref(baseline, first).and_then(|b| b.sections.first().cloned());
        if let Some(s) = beam_ref(spec, first).and_then(|b| b.sections.first().cloned()) {
            ui.label(format!(
                "Wings ({}): every section, both wings",
                wings.join(", ")
            ));
            wing_sections_ui(ui, cx, spec, &wings, s, base.as_ref());
            wing_stations_ui(ui, cx, spec, baseline, &wings);
            wing_damping_ui(ui, cx, spec, baseline, &wings);
        }
    }
    airframe_damping_ui(ui, cx, spec, baseline);
}

/// Mass per length and the three stiffnesses of the first wing's first section `s`, written to
/// every section of every wing when one changes.
fn wing_sections_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    spec: &mut VehicleSpec,
    wings: &[String],
    mut s: SectionSpec,
    base: Option<&SectionSpec>,
) {
    let mut changed = false;
    for (id, label, unit, range, value, bv) in [
        (
            "wing_mass_per_length",
            "mass/length",
            "kg/m",
            (10.0, 500.0),
            &mut s.mass_per_length_kg_m,
            base.map(|b| b.mass_per_length_kg_m),
        ),
        (
            "wing_ei_flap",
            "EI flap",
            "N m²",
            (1e5, 1e9),
            &mut s.ei_flap_n_m2,
            base.map(|b| b.ei_flap_n_m2),
        ),
        (
            "wing_ei_chord",
            "EI chord",
            "N m²",
            (1e5, 1e9),
            &mut s.ei_chord_n_m2,
            base.map(|b| b.ei_chord_n_m2),
        ),
        (
            "wing_gj",
            "GJ",
            "N m²",
            (1e5, 1e9),
            &mut s.gj_n_m2,
            base.map(|b| b.gj_n_m2),
        ),
    ] {
        changed |= number(
            ui,
            cx,
            Field {
                id: id.into(),
                label,
                unit,
                range,
                log: true,
                accept: Accept::Positive,
                baseline: bv,
            },
            value,
        );
    }
    if changed {
        for w in wings {
            if let Some(beam) = beam_mut(spec, w) {
                for sec in &mut beam.sections {
                    sec.mass_per_length_kg_m = s.mass_per_length_kg_m;
                    sec.ei_flap_n_m2 = s.ei_flap_n_m2;
                    sec.ei_chord_n_m2 = s.ei_chord_n_m2;
                    sec.gj_n_m2 = s.gj_n_m2;
                }
            }
        }
    }
}

/// Where station `i` of `b` lies between its first and last station: distance from the first
/// over the root-to-tip distance (`None` for a beam of zero length).
fn station_fraction(b: &BeamSpec, i: usize) -> Option<f64> {
    let (r, t) = (b.stations.first()?, b.stations.last()?);
    let root = Point3::from(r.position_m);
    let len = nalgebra::distance(&Point3::from(t.position_m), &root);
    (len > 0.0).then(|| nalgebra::distance(&Point3::from(b.stations[i].position_m), &root) / len)
}

/// Interior stations (e.g. the inner engine) as a fraction of the root-to-tip length, both wings
/// alike; the end stations stay.
fn wing_stations_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    spec: &mut VehicleSpec,
    baseline: &VehicleSpec,
    wings: &[String],
) {
    let Some(first) = wings.first() else {
        return;
    };
    let n_st = beam_ref(spec, first).map_or(0, |b| b.stations.len());
    for i in 1..n_st.saturating_sub(1) {
        let Some(b) = beam_ref(spec, first) else {
            break;
        };
        let name = b.stations[i].name.clone();
        let Some(mut frac) = station_fraction(b, i) else {
            continue;
        };
        let lo = station_fraction(b, i - 1).unwrap_or(0.0);
        let hi = station_fraction(b, i + 1).unwrap_or(1.0);
        let base = beam_ref(baseline, first).and_then(|bb| {
            bb.stations
                .iter()
                .position(|s| s.name == name)
                .and_then(|j| station_fraction(bb, j))
        });
        let label = format!("{name} station");
        if number(
            ui,
            cx,
            Field {
                id: format!("wing_station_{name}"),
                label: &label,
                unit: "of span",
                range: (lo + 0.02, hi - 0.02),
                log: false,
                accept: Accept::Within(lo + 0.01, hi - 0.01),
                baseline: base,
            },
            &mut frac,
        ) {
            for w in wings {
                if let Some(beam) = beam_mut(spec, w)
                    && beam.stations.len() == n_st
                {
                    let r = Point3::from(beam.stations[0].position_m);
                    let t = Point3::from(beam.stations[n_st - 1].position_m);
                    beam.stations[i].position_m = (r + (t - r) * frac).into();
                }
            }
        }
    }
}

/// The modal damping ratio of the wings (when the first wing has modal damping), both alike.
fn wing_damping_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    spec: &mut VehicleSpec,
    baseline: &VehicleSpec,
    wings: &[String],
) {
    let Some(first) = wings.first() else {
        return;
    };
    let modal_ratio = |b: &BeamSpec| match b.damping {
        DampingSpec::Modal { ratio } => Some(ratio),
        _ => None,
    };
    let Some(mut r) = beam_ref(spec, first).and_then(modal_ratio) else {
        return;
    };
    if number(
        ui,
        cx,
        Field {
            id: "wing_damping_ratio".into(),
            label: "wing modal damping",
            unit: "",
            range: (0.001, 0.2),
            log: true,
            accept: Accept::Within(0.0, 1.0),
            baseline: beam_ref(baseline, first).and_then(modal_ratio),
        },
        &mut r,
    ) {
        for w in wings {
            if let Some(beam) = beam_mut(spec, w) {
                beam.damping = DampingSpec::Modal { ratio: r };
            }
        }
    }
}

/// The damping ratio of every modal component's elastic modes (one value per component, shown
/// as its first mode's).
fn airframe_damping_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    spec: &mut VehicleSpec,
    baseline: &VehicleSpec,
) {
    for c in spec.components.iter_mut() {
        if let ComponentSpec::Modal(m) = &mut c.model
            && let Some(first) = m.modes.first()
        {
            let mut zeta = first.damping_ratio;
            let base = baseline.component(&c.name).and_then(|b| match b {
                ComponentSpec::Modal(bm) => bm.modes.first().map(|m| m.damping_ratio),
                _ => None,
            });
            let label = format!("{} modal damping", c.name);
            if number(
                ui,
                cx,
                Field {
                    id: format!("{}_damping_ratio", c.name),
                    label: &label,
                    unit: "",
                    range: (0.001, 0.2),
                    log: true,
                    accept: Accept::Within(0.0, 1.0),
                    baseline: base,
                },
                &mut zeta,
            ) {
                for mode in &mut m.modes {
                    mode.damping_ratio = zeta;
                }
            }
        }
    }
}
