//! Editing the configuration: rotors (add, duplicate, remove, move; name, group, spin, blades,
//! speed, phase, mass, 1P and N_b/rev hub loads), seats (add, duplicate, remove, move to another
//! node) and flight conditions (default incidence; per rotor or group: incidence, turning, speed,
//! own loads).
//!
//! Every edit is a candidate scenario checked by the core validator
//! ([`crate::model::validate::validate`]) before it enters the model ([`gate`]): a refused edit
//! is shown inline with the validator's field path and reason, what was typed stays in the field
//! (a draft), and the model keeps its last valid value. Undo covers every accepted edit (the
//! session records a step when the interaction ends).

use super::panels::{Accept, Field, PanelCtx, number};
use crate::analyses::seat_map::move_seat;
use crate::model::components::{SeatSpec, Vec3};
use crate::model::operation::{
    FlightSpec, HubLoads, OperationSpec, PAPER_SPEED_HZ, PAPER_THRUST_1P_N, RotorSetting,
    RotorSpec, Spin,
};
use crate::model::validate::{component_node_names, validate};
use crate::model::{ComponentEntry, ComponentSpec, ConnectionSpec, VehicleSpec};
use eframe::egui;

/// Node positions of the assembled vehicle: `("<component>/<node>", position)`.
pub type NodePositions = Vec<(String, Vec3)>;

/// Puts `candidate` into `spec` if the core validator accepts it (or refuses it for the same
/// reason as the current model, which the edit did not cause); otherwise records the refusal
/// under field `id` as "path: reason" and leaves `spec` as it is. Returns whether it went in.
pub fn gate(
    spec: &mut VehicleSpec,
    candidate: VehicleSpec,
    id: &str,
    cx: &mut PanelCtx<'_>,
) -> bool {
    match validate(&candidate) {
        Ok(_) => {}
        Err(e) if validate(spec).err().is_some_and(|c| c == e) => {}
        Err(e) => {
            cx.errors
                .insert(id.to_owned(), format!("{}: {}", e.path, e.reason));
            return false;
        }
    }
    cx.errors.remove(id);
    cx.texts.remove(id);
    *spec = candidate;
    true
}

/// A one-line text entry showing the draft of a refused entry if there is one; returns the text
/// when the user changed it.
fn text_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    id: &str,
    label: &str,
    value: &str,
) -> Option<String> {
    let mut text = cx
        .texts
        .get(id)
        .cloned()
        .unwrap_or_else(|| value.to_owned());
    let r = ui
        .horizontal(|ui| {
            let l = ui.label(label).id;
            ui.add(egui::TextEdit::singleline(&mut text).desired_width(150.0))
                .labelled_by(l)
        })
        .inner;
    cx.rects.push((format!("text_{id}"), r.rect));
    if r.changed() {
        cx.texts.insert(id.to_owned(), text.clone());
        return Some(text);
    }
    None
}

/// The refusal recorded under `id`, shown in the error colour.
fn refusal_ui(ui: &mut egui::Ui, cx: &PanelCtx<'_>, id: &str) {
    if let Some(reason) = cx.errors.get(id) {
        ui.colored_label(
            ui.visuals().error_fg_color,
            format!("refused: {reason} (the model keeps its last valid value)"),
        );
    }
}

/// `"<component>/<node>"` of every node of the structure (every component but the seats).
pub fn structure_nodes(spec: &VehicleSpec) -> Vec<String> {
    spec.components
        .iter()
        .filter(|c| !matches!(c.model, ComponentSpec::Seat(_)))
        .flat_map(|c| {
            component_node_names(&c.model)
                .into_iter()
                .map(move |n| format!("{}/{n}", c.name))
        })
        .collect()
}

/// `base` if no name in `taken` is it, else `base2`, `base3`, …
pub fn unique_name(base: &str, taken: &[&str]) -> String {
    if !taken.contains(&base) {
        return base.to_owned();
    }
    (2..)
        .map(|k| format!("{base}{k}"))
        .find(|n| !taken.contains(&n.as_str()))
        .unwrap_or_else(|| base.to_owned())
}

/// A node picker (combo box over `nodes`); returns the node chosen this frame.
fn node_pick_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    id: &str,
    current: &str,
    nodes: &[String],
) -> Option<String> {
    let mut picked = None;
    let r = egui::ComboBox::new(id.to_owned(), "pick node")
        .selected_text(current.to_owned())
        .width(190.0)
        .show_ui(ui, |ui| {
            for n in nodes {
                let item = ui.selectable_label(n == current, n);
                cx.rects.push((format!("{id}_{n}"), item.rect));
                if item.clicked() {
                    picked = Some(n.clone());
                }
            }
        });
    cx.rects.push((id.to_owned(), r.response.rect));
    picked
}

// ---------------------------------------------------------------- rotors

/// What a rotor's buttons asked for.
enum RotorAction {
    Duplicate(usize),
    Remove(usize),
}

/// A new rotor at `node`: the first rotor's data if there is one, else the paper's.
fn new_rotor(op: &OperationSpec, node: &str) -> RotorSpec {
    let taken: Vec<&str> = op.rotors.iter().map(|r| r.name.as_str()).collect();
    let name = unique_name("rotor", &taken);
    match op.rotors.first() {
        Some(first) => RotorSpec {
            name,
            node: node.to_owned(),
            group: String::new(),
            ..first.clone()
        },
        None => RotorSpec::paper(&name, node),
    }
}

/// Renames rotor `i`, following it in every flight setting that selects it by name.
fn rename_rotor(op: &mut OperationSpec, i: usize, name: String) {
    let Some(old) = op.rotors.get(i).map(|r| r.name.clone()) else {
        return;
    };
    for f in &mut op.flights {
        for s in f.rotors.iter_mut().filter(|s| s.select == old) {
            s.select = name.clone();
        }
    }
    if let Some(r) = op.rotors.get_mut(i) {
        r.name = name;
    }
}

/// Removes rotor `i` and the flight settings that select it by name (not its group's).
fn remove_rotor(op: &mut OperationSpec, i: usize) {
    if i >= op.rotors.len() {
        return;
    }
    let r = op.rotors.remove(i);
    let group_of_that_name = op.rotors.iter().any(|o| o.group == r.name);
    for f in &mut op.flights {
        f.rotors
            .retain(|s| s.select != r.name || group_of_that_name);
    }
}

/// The rotors panel; edits go through [`gate`].
pub fn rotors_ui(ui: &mut egui::Ui, cx: &mut PanelCtx<'_>, spec: &mut VehicleSpec) {
    super::help::button(ui, super::help::Topic::Engines);
    let nodes = structure_nodes(spec);
    let mut op = spec.operation_or_default();
    let mut edited: Option<String> = None;
    let mut action = None;
    for i in 0..op.rotors.len() {
        let r = &op.rotors[i];
        let title = format!("{} — {} ({:.0} rpm)", r.name, r.node, r.speed_rpm());
        egui::CollapsingHeader::new(title)
            .id_salt(format!("rotor_{i}"))
            .default_open(false)
            .show(ui, |ui| {
                if let Some(id) = rotor_ui(ui, cx, &mut op, i, &nodes) {
                    edited = Some(id);
                }
                ui.horizontal(|ui| {
                    let d = ui.button("Duplicate rotor");
                    cx.rects.push((format!("rotor{i}_duplicate"), d.rect));
                    if d.clicked() {
                        action = Some(RotorAction::Duplicate(i));
                    }
                    let rm = ui.add_enabled(op.rotors.len() > 1, egui::Button::new("Remove rotor"));
                    cx.rects.push((format!("rotor{i}_remove"), rm.rect));
                    if rm.clicked() {
                        action = Some(RotorAction::Remove(i));
                    }
                });
            });
    }
    let add = ui.button("Add rotor");
    cx.rects.push(("add_rotor".to_owned(), add.rect));
    if add.clicked() {
        let used: Vec<&str> = op.rotors.iter().map(|r| r.node.as_str()).collect();
        let node = nodes
            .iter()
            .find(|n| !used.contains(&n.as_str()))
            .or(nodes.first());
        if let Some(node) = node {
            let r = new_rotor(&op, node);
            op.rotors.push(r);
            edited = Some("rotors".to_owned());
        }
    }
    match action {
        Some(RotorAction::Duplicate(i)) => {
            if let Some(r) = op.rotors.get(i).cloned() {
                let taken: Vec<&str> = op.rotors.iter().map(|r| r.name.as_str()).collect();
                let name = unique_name(&format!("{} copy", r.name), &taken);
                op.rotors.insert(i + 1, RotorSpec { name, ..r });
                edited = Some("rotors".to_owned());
            }
        }
        Some(RotorAction::Remove(i)) => {
            remove_rotor(&mut op, i);
            edited = Some("rotors".to_owned());
        }
        None => {}
    }
    refusal_ui(ui, cx, "rotors");
    if let Some(id) = edited {
        let mut candidate = spec.clone();
        candidate.operation = Some(op);
        gate(spec, candidate, &id, cx);
    }
}

/// One rotor's fields; returns the id of the field edited this frame.
fn rotor_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    op: &mut OperationSpec,
    i: usize,
    nodes: &[String],
) -> Option<String> {
    let mut edited = None;
    let id = |f: &str| format!("rotor{i}_{f}");
    let (name, group, node) = {
        let r = &op.rotors[i];
        (r.name.clone(), r.group.clone(), r.node.clone())
    };
    if let Some(t) = text_ui(ui, cx, &id("name"), "name", &name) {
        rename_rotor(op, i, t);
        edited = Some(id("name"));
    }
    refusal_ui(ui, cx, &id("name"));
    if let Some(t) = text_ui(ui, cx, &id("group"), "group", &group) {
        op.rotors[i].group = t;
        edited = Some(id("group"));
    }
    refusal_ui(ui, cx, &id("group"));
    if let Some(t) = text_ui(ui, cx, &id("node"), "node", &node) {
        op.rotors[i].node = t;
        edited = Some(id("node"));
    }
    if let Some(n) = node_pick_ui(ui, cx, &id("node_pick"), &node, nodes) {
        cx.texts.remove(&id("node"));
        op.rotors[i].node = n;
        edited = Some(id("node"));
    }
    refusal_ui(ui, cx, &id("node"));
    let r = &mut op.rotors[i];
    ui.horizontal(|ui| {
        ui.label("spin");
        for (s, label) in [(Spin::Ccw, "ccw"), (Spin::Cw, "cw")] {
            let b = ui.selectable_value(&mut r.spin, s, label);
            if b.changed() {
                edited = Some(id("spin"));
            }
        }
    });
    if rotor_numbers_ui(ui, cx, r, i) {
        edited = Some(id("numbers"));
    }
    refusal_ui(ui, cx, &id("numbers"));
    egui::CollapsingHeader::new("1P hub loads")
        .id_salt(id("loads_1p"))
        .show(ui, |ui| {
            if loads_ui(ui, cx, &id("loads_1p"), &mut r.loads_1p) {
                edited = Some(id("loads_1p"));
            }
        });
    let nb = format!("{}P (blade passage) hub loads", r.blades);
    egui::CollapsingHeader::new(nb)
        .id_salt(id("loads_nb"))
        .show(ui, |ui| {
            if loads_ui(ui, cx, &id("loads_nb"), &mut r.loads_nb) {
                edited = Some(id("loads_nb"));
            }
        });
    edited
}

/// Blades, speed (Hz and rpm), phase and added mass of a rotor.
fn rotor_numbers_ui(ui: &mut egui::Ui, cx: &mut PanelCtx<'_>, r: &mut RotorSpec, i: usize) -> bool {
    let id = |f: &str| format!("rotor{i}_{f}");
    let field = |id: String, label: &'static str, unit: &'static str, range, log, accept| Field {
        id,
        label,
        unit,
        range,
        log,
        accept,
        baseline: None,
    };
    let mut changed = false;
    let mut blades = f64::from(r.blades);
    if number(
        ui,
        cx,
        field(
            id("blades"),
            "blades",
            "",
            (1.0, 12.0),
            false,
            Accept::Within(1.0, 12.0),
        ),
        &mut blades,
    ) {
        r.blades = blades.round() as u32;
        changed = true;
    }
    changed |= number(
        ui,
        cx,
        field(
            id("speed_hz"),
            "speed",
            "Hz",
            (2.0, 80.0),
            true,
            Accept::Within(0.01, 1000.0),
        ),
        &mut r.speed_hz,
    );
    let mut rpm = r.speed_rpm();
    if number(
        ui,
        cx,
        field(
            id("speed_rpm"),
            "speed",
            "rpm",
            (120.0, 4800.0),
            true,
            Accept::Within(0.6, 60_000.0),
        ),
        &mut rpm,
    ) {
        r.speed_hz = rpm / 60.0;
        changed = true;
    }
    changed |= number(
        ui,
        cx,
        field(
            id("phase_deg"),
            "phase",
            "°",
            (-180.0, 180.0),
            false,
            Accept::Within(-360.0, 360.0),
        ),
        &mut r.phase_deg,
    );
    changed |= number(
        ui,
        cx,
        field(
            id("mass_kg"),
            "added mass",
            "kg",
            (0.0, 500.0),
            false,
            Accept::NonNegative,
        ),
        &mut r.mass_kg,
    );
    changed
}

/// The six components of one harmonic: amplitude and phase each.
fn loads_ui(ui: &mut egui::Ui, cx: &mut PanelCtx<'_>, id: &str, l: &mut HubLoads) -> bool {
    let mut changed = false;
    let rows = ["F_x (thrust)", "F_y", "F_z", "M_x (torque)", "M_y", "M_z"];
    egui::Grid::new(id.to_owned())
        .num_columns(3)
        .show(ui, |ui| {
            ui.label("");
            ui.label("amplitude");
            ui.label("phase, °");
            ui.end_row();
            for (c, row) in rows.iter().enumerate() {
                let (a, p, unit) = if c < 3 {
                    (&mut l.force_n[c], &mut l.force_phase_deg[c], "N")
                } else {
                    (
                        &mut l.moment_n_m[c - 3],
                        &mut l.moment_phase_deg[c - 3],
                        "N m",
                    )
                };
                let label = ui.label(*row).id;
                changed |= drag_ui(
                    ui,
                    cx,
                    &format!("{id}_{c}_amp"),
                    label,
                    unit,
                    Accept::NonNegative,
                    a,
                );
                changed |= drag_ui(
                    ui,
                    cx,
                    &format!("{id}_{c}_phase"),
                    label,
                    "°",
                    Accept::Within(-360.0, 360.0),
                    p,
                );
                ui.end_row();
            }
        });
    for c in 0..6 {
        for part in ["amp", "phase"] {
            refusal_ui(ui, cx, &format!("{id}_{c}_{part}"));
        }
    }
    changed
}

/// A compact numeric entry (no slider) labelled by `label`; refuses what `accept` refuses.
fn drag_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    id: &str,
    label: egui::Id,
    unit: &str,
    accept: Accept,
    value: &mut f64,
) -> bool {
    let mut typed = cx.drafts.get(id).copied().unwrap_or(*value);
    let r = ui
        .add(
            egui::DragValue::new(&mut typed)
                .speed(1.0)
                .max_decimals(4)
                .suffix(format!(" {unit}")),
        )
        .labelled_by(label);
    cx.rects.push((format!("field_{id}"), r.rect));
    if !r.changed() {
        return false;
    }
    match accept.check(typed) {
        Ok(()) => {
            *value = typed;
            cx.errors.remove(id);
            cx.drafts.remove(id);
            true
        }
        Err(reason) => {
            cx.errors.insert(id.to_owned(), reason);
            cx.drafts.insert(id.to_owned(), typed);
            false
        }
    }
}

// ---------------------------------------------------------------- seats

/// Seat components and the node each is attached to.
fn seats(spec: &VehicleSpec) -> Vec<(String, Option<String>)> {
    crate::analyses::report::occupants(spec)
        .into_iter()
        .map(|s| {
            let at = crate::analyses::response::seat_attachment(spec, &s);
            (s, at)
        })
        .collect()
}

fn position_of(positions: &NodePositions, node: &str) -> Option<Vec3> {
    positions.iter().find(|(n, _)| n == node).map(|(_, p)| *p)
}

/// `spec` with a new seat component (a copy of `template`, or the paper's seat) named `name`,
/// its floor rigidly attached to `node` at that node's position.
pub fn with_new_seat(
    spec: &VehicleSpec,
    template: Option<&SeatSpec>,
    name: &str,
    node: &str,
    at: Vec3,
) -> VehicleSpec {
    let mut seat = template
        .cloned()
        .unwrap_or_else(|| SeatSpec::paper_default(at));
    seat.floor_position_m = at;
    let mut out = spec.clone();
    out.components.push(ComponentEntry {
        name: name.to_owned(),
        model: ComponentSpec::Seat(seat),
    });
    out.connections.push(ConnectionSpec::Rigid {
        master: node.to_owned(),
        slave: format!("{name}/floor"),
    });
    out
}

/// `spec` without seat `name`: its component, its connections, inputs and outputs.
pub fn without_seat(spec: &VehicleSpec, name: &str) -> VehicleSpec {
    let mut out = spec.clone();
    let prefix = format!("{name}/");
    let mentions = |r: &String| r.starts_with(&prefix);
    out.components.retain(|c| c.name != name);
    out.connections.retain(|c| match c {
        ConnectionSpec::Rigid { master, slave } => !mentions(master) && !mentions(slave),
        ConnectionSpec::Spring { a, b, .. } => !mentions(a) && !mentions(b),
        ConnectionSpec::Base { node, .. } => !mentions(node),
    });
    out.inputs.retain(|i| !mentions(i));
    out.outputs.retain(|o| !mentions(o));
    out
}

/// The seats panel: every seat with the node it is attached to (move it by picking another),
/// duplicate, remove; add a seat at a chosen node. Edits go through [`gate`].
pub fn seats_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    spec: &mut VehicleSpec,
    positions: &NodePositions,
    new_seat_node: &mut String,
) {
    let nodes = structure_nodes(spec);
    let all = seats(spec);
    let taken: Vec<&str> = spec.components.iter().map(|c| c.name.as_str()).collect();
    let mut candidate: Option<(VehicleSpec, String)> = None;
    for (i, (name, at)) in all.iter().enumerate() {
        let id = format!("seat{i}");
        ui.horizontal_wrapped(|ui| {
            ui.strong(name);
            let current = at.clone().unwrap_or_else(|| "(not attached)".to_owned());
            if let Some(node) = node_pick_ui(ui, cx, &format!("{id}_node"), &current, &nodes) {
                let p = position_of(positions, &node)
                    .or(spec.seat(name).map(|s| s.floor_position_m))
                    .unwrap_or([0.0; 3]);
                match move_seat(spec, name, &node, p) {
                    Ok(moved) => candidate = Some((moved, format!("{id}_node"))),
                    Err(e) => {
                        cx.errors.insert(format!("{id}_node"), e.to_string());
                    }
                }
            }
            let d = ui.button("Duplicate seat");
            cx.rects.push((format!("{id}_duplicate"), d.rect));
            if d.clicked()
                && let Some(node) = at
            {
                let p = spec.seat(name).map_or([0.0; 3], |s| s.floor_position_m);
                let new = unique_name(&format!("{name}_copy"), &taken);
                candidate = Some((
                    with_new_seat(spec, spec.seat(name), &new, node, p),
                    "seats".into(),
                ));
            }
            let rm = ui.add_enabled(all.len() > 1, egui::Button::new("Remove seat"));
            cx.rects.push((format!("{id}_remove"), rm.rect));
            if rm.clicked() {
                candidate = Some((without_seat(spec, name), "seats".into()));
            }
        });
        refusal_ui(ui, cx, &format!("{id}_node"));
    }
    ui.horizontal_wrapped(|ui| {
        if new_seat_node.is_empty() || !nodes.contains(new_seat_node) {
            *new_seat_node = default_seat_node(&nodes, &all);
        }
        if let Some(n) = node_pick_ui(ui, cx, "new_seat_node", new_seat_node, &nodes) {
            *new_seat_node = n;
        }
        let add = ui.button("Add seat");
        cx.rects.push(("add_seat".to_owned(), add.rect));
        if add.clicked() {
            let p = position_of(positions, new_seat_node).unwrap_or([0.0; 3]);
            let name = unique_name("seat", &taken);
            let template = all.first().and_then(|(s, _)| spec.seat(s));
            candidate = Some((
                with_new_seat(spec, template, &name, new_seat_node, p),
                "seats".into(),
            ));
        }
    });
    refusal_ui(ui, cx, "seats");
    if let Some((c, id)) = candidate {
        gate(spec, c, &id, cx);
    }
}

/// The first `_floor` node no seat is attached to, else the first free node, else the first.
fn default_seat_node(nodes: &[String], seats: &[(String, Option<String>)]) -> String {
    let used = |n: &String| seats.iter().any(|(_, at)| at.as_ref() == Some(n));
    nodes
        .iter()
        .find(|n| n.ends_with("_floor") && !used(n))
        .or_else(|| nodes.iter().find(|n| !used(n)))
        .or(nodes.first())
        .cloned()
        .unwrap_or_default()
}

/// Actions on a node picked in the 3-D view: a rotor on it, or the seat of `occupant` moved to
/// it. Only structure nodes take either.
pub fn picked_node_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    spec: &mut VehicleSpec,
    node: &str,
    occupant: Option<&str>,
    positions: &NodePositions,
) {
    let mut candidate = None;
    ui.horizontal_wrapped(|ui| {
        ui.label(format!("picked {node}:"));
        if !structure_nodes(spec).iter().any(|n| n == node) {
            ui.small("(a seat node: pick a node of the structure)");
            return;
        }
        let add = ui.button("Add rotor here");
        cx.rects.push(("pick_add_rotor".to_owned(), add.rect));
        if add.clicked() {
            let mut op = spec.operation_or_default();
            let r = new_rotor(&op, node);
            op.rotors.push(r);
            let mut c = spec.clone();
            c.operation = Some(op);
            candidate = Some(c);
        }
        if let Some(seat) = occupant {
            let mv = ui.button(format!("Move {seat}'s seat here"));
            cx.rects.push(("pick_move_seat".to_owned(), mv.rect));
            if mv.clicked() {
                let p = position_of(positions, node).unwrap_or([0.0; 3]);
                match move_seat(spec, seat, node, p) {
                    Ok(c) => candidate = Some(c),
                    Err(e) => {
                        cx.errors.insert("picked_node".to_owned(), e.to_string());
                    }
                }
            }
        }
    });
    refusal_ui(ui, cx, "picked_node");
    if let Some(c) = candidate {
        gate(spec, c, "picked_node", cx);
    }
}

// ---------------------------------------------------------------- flight conditions

/// The flight conditions panel: name and default incidence of each; per rotor or group settings;
/// add and remove conditions and settings. Edits go through [`gate`].
pub fn flights_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    spec: &mut VehicleSpec,
    baseline: &VehicleSpec,
) {
    super::help::button(ui, super::help::Topic::Flight);
    let base_op = baseline.operation_or_default();
    let mut op = spec.operation_or_default();
    let mut choices: Vec<String> = op.rotors.iter().map(|r| r.name.clone()).collect();
    for r in &op.rotors {
        if !r.group.is_empty() && !choices.contains(&r.group) {
            choices.push(r.group.clone());
        }
    }
    let mut edited = None;
    let mut remove = None;
    for i in 0..op.flights.len() {
        let title = format!("{} ({}°)", op.flights[i].name, op.flights[i].incidence_deg);
        egui::CollapsingHeader::new(title)
            .id_salt(format!("flight_{i}"))
            .default_open(i == 0)
            .show(ui, |ui| {
                let base = base_op.flights.get(i).map(|b| b.incidence_deg);
                if let Some(id) = flight_ui(ui, cx, &mut op.flights[i], i, &choices, base) {
                    edited = Some(id);
                }
                let rm = ui.add_enabled(
                    op.flights.len() > 1,
                    egui::Button::new("Remove flight condition"),
                );
                if rm.clicked() {
                    remove = Some(i);
                }
            });
    }
    if let Some(i) = remove {
        op.flights.remove(i);
        edited = Some("flights".to_owned());
    }
    let add = ui.button("Add flight condition");
    cx.rects.push(("add_flight".to_owned(), add.rect));
    if add.clicked() {
        let taken: Vec<&str> = op.flights.iter().map(|f| f.name.as_str()).collect();
        let name = unique_name("flight", &taken);
        let incidence_deg = op.flights.first().map_or(0.0, |f| f.incidence_deg);
        op.flights.push(FlightSpec {
            name,
            incidence_deg,
            rotors: Vec::new(),
        });
        edited = Some("flights".to_owned());
    }
    refusal_ui(ui, cx, "flights");
    if let Some(id) = edited {
        let mut candidate = spec.clone();
        candidate.operation = Some(op);
        gate(spec, candidate, &id, cx);
    }
}

/// One flight condition's fields; returns the id of the field edited this frame.
fn flight_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    f: &mut FlightSpec,
    i: usize,
    choices: &[String],
    base_incidence: Option<f64>,
) -> Option<String> {
    let mut edited = None;
    let id = |x: &str| format!("flight{i}_{x}");
    if let Some(t) = text_ui(ui, cx, &id("name"), "name", &f.name.clone()) {
        f.name = t;
        edited = Some(id("name"));
    }
    refusal_ui(ui, cx, &id("name"));
    if number(
        ui,
        cx,
        Field {
            id: id("incidence_deg"),
            label: "default incidence",
            unit: "°",
            range: (0.0, 90.0),
            log: false,
            accept: Accept::Within(-180.0, 180.0),
            baseline: base_incidence,
        },
        &mut f.incidence_deg,
    ) {
        edited = Some(id("incidence_deg"));
    }
    let mut remove = None;
    for k in 0..f.rotors.len() {
        ui.separator();
        if let Some(e) = setting_ui(
            ui,
            cx,
            &mut f.rotors[k],
            &id(&format!("setting{k}")),
            choices,
        ) {
            edited = Some(e);
        }
        if ui.small_button("remove this setting").clicked() {
            remove = Some(k);
        }
    }
    if let Some(k) = remove {
        f.rotors.remove(k);
        edited = Some(id("settings"));
    }
    let add = ui.button("Add rotor/group setting");
    cx.rects.push((id("add_setting"), add.rect));
    if add.clicked() {
        f.rotors.push(RotorSetting {
            select: choices.first().cloned().unwrap_or_default(),
            ..RotorSetting::default()
        });
        edited = Some(id("settings"));
    }
    refusal_ui(ui, cx, &id("settings"));
    edited
}

/// An optional number: a checkbox "set" and, when set, its field.
fn optional_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    field: Field<'_>,
    default: f64,
    value: &mut Option<f64>,
) -> bool {
    let mut on = value.is_some();
    let mut changed = false;
    let label = format!("set {}", field.label);
    if ui.checkbox(&mut on, label).changed() {
        *value = on.then_some(value.unwrap_or(default));
        changed = true;
    }
    if let Some(v) = value {
        changed |= number(ui, cx, field, v);
    }
    changed
}

/// One per rotor/group setting of a flight condition.
fn setting_ui(
    ui: &mut egui::Ui,
    cx: &mut PanelCtx<'_>,
    s: &mut RotorSetting,
    id: &str,
    choices: &[String],
) -> Option<String> {
    let mut edited = None;
    let sel = format!("{id}_select");
    if let Some(t) = text_ui(ui, cx, &sel, "rotor or group", &s.select.clone()) {
        s.select = t;
        edited = Some(sel.clone());
    }
    if let Some(n) = node_pick_ui(
        ui,
        cx,
        &format!("{id}_select_pick"),
        &s.select.clone(),
        choices,
    ) {
        cx.texts.remove(&sel);
        s.select = n;
        edited = Some(sel.clone());
    }
    refusal_ui(ui, cx, &sel);
    let turning = format!("{id}_turning");
    ui.horizontal(|ui| {
        ui.label("turning");
        for (v, label) in [
            (None, "as the rotor"),
            (Some(true), "turns"),
            (Some(false), "stopped"),
        ] {
            let r = ui.selectable_label(s.turning == v, label);
            cx.rects.push((format!("{turning}_{label}"), r.rect));
            if r.clicked() && s.turning != v {
                s.turning = v;
                edited = Some(turning.clone());
            }
        }
    });
    refusal_ui(ui, cx, &turning);
    let field = |f: &str, label: &'static str, unit: &'static str, range, accept| Field {
        id: format!("{id}_{f}"),
        label,
        unit,
        range,
        log: false,
        accept,
        baseline: None,
    };
    if optional_ui(
        ui,
        cx,
        field(
            "incidence_deg",
            "incidence",
            "°",
            (0.0, 90.0),
            Accept::Within(-180.0, 180.0),
        ),
        90.0,
        &mut s.incidence_deg,
    ) {
        edited = Some(format!("{id}_incidence_deg"));
    }
    if optional_ui(
        ui,
        cx,
        field(
            "speed_hz",
            "speed",
            "Hz",
            (2.0, 80.0),
            Accept::Within(0.01, 1000.0),
        ),
        PAPER_SPEED_HZ,
        &mut s.speed_hz,
    ) {
        edited = Some(format!("{id}_speed_hz"));
    }
    let loads = format!("{id}_loads_1p");
    let mut own = s.loads_1p.is_some();
    if ui
        .checkbox(&mut own, "own 1P loads in this condition")
        .changed()
    {
        s.loads_1p = own.then(|| HubLoads::thrust(PAPER_THRUST_1P_N));
        edited = Some(loads.clone());
    }
    if let Some(l) = &mut s.loads_1p
        && loads_ui(ui, cx, &loads, l)
    {
        edited = Some(loads.clone());
    }
    refusal_ui(ui, cx, &loads);
    edited
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn paper() -> VehicleSpec {
        crate::app::session::parse_scenario("paper", crate::app::session::PRESETS[0].1).unwrap()
    }

    /// A seat added at a node and then removed leaves exactly the scenario it started from; the
    /// added one is a valid scenario with the seat attached where asked.
    #[test]
    fn a_seat_added_then_removed_leaves_the_scenario_unchanged() {
        let spec = paper();
        let added = with_new_seat(
            &spec,
            None,
            "seat",
            "airframe/copilot_floor",
            [-1.0, -0.33, 0.35],
        );
        validate(&added).unwrap();
        assert_eq!(
            crate::analyses::response::seat_attachment(&added, "seat").as_deref(),
            Some("airframe/copilot_floor")
        );
        assert_eq!(without_seat(&added, "seat"), spec);
    }

    /// Renaming a rotor follows it in the flight settings that select it; removing it drops them.
    #[test]
    fn rename_and_remove_keep_flight_settings_consistent() {
        let mut op = paper().operation_or_default();
        op.flights[0].rotors.push(RotorSetting {
            select: op.rotors[0].name.clone(),
            turning: Some(false),
            ..RotorSetting::default()
        });
        rename_rotor(&mut op, 0, "left inner".into());
        assert_eq!(op.flights[0].rotors[0].select, "left inner");
        op.validate().unwrap();
        remove_rotor(&mut op, 0);
        assert!(op.flights[0].rotors.is_empty());
        op.validate().unwrap();
        assert_eq!(unique_name("rotor", &["rotor", "rotor2"]), "rotor3");
    }
}
