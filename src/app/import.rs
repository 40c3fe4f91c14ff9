//! The import dialog: files of another program dropped on the app (NASTRAN `.f06`, `.pch`,
//! `.bdf`/`.dat`, universal files `.unv`/`.uff`, FE matrices `.mtx`/`.op4` with their DOF map
//! and grid CSVs: [`super::import_matrices`]) are read with the core's readers
//! ([`crate::import`]); files dropped together (or while the dialog is open) are read together.
//! The dialog shows what they hold (grids, modes with frequency and generalised mass, mass
//! properties and their source), maps file grids to the attachment node names of a component
//! of the scenario (for a new component, the node names of any component: the one it takes the
//! place of), optionally overrides the mass properties (as the CLI's `--mass-kg`, `--cg-m`,
//! `--inertia-kg-m2`), and replaces that modal component or adds a new one through the
//! session's undo history. Nothing is applied unless the conversion succeeds and the resulting scenario
//! validates and computes; otherwise the current model is kept and the reader's
//! `file:line: field: reason` is shown.

use std::collections::{BTreeMap, BTreeSet};

use eframe::egui;

use super::UamComfortApp;
use super::import_matrices::{self, MatrixFiles};
use super::platform;
use crate::import::MassProperties;
use crate::import::component::{
    Imported, MassSource, NodeRequest, Request, from_nastran, from_uff,
};
use crate::import::inspect::{FileContent, Format, Inventory, inventory};
use crate::import::nastran::bdf::read_bulk_str;
use crate::import::nastran::f06::read_f06_str;
use crate::import::nastran::pch::read_pch_str;
use crate::import::uff::read_uff_str;
use crate::model::validate::component_node_names;
use crate::model::{ComponentEntry, ComponentSpec, VehicleSpec};

/// What the import does with the converted component.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Target {
    /// Replace the modal component of this name (its name and node names are kept, so its
    /// connections, rotors and outputs still resolve).
    Replace(String),
    /// Add a new component of this name.
    Add(String),
}

/// The dialog's state.
#[derive(Default)]
pub struct ImportDialog {
    /// Whether the window is shown.
    pub open: bool,
    /// Files read, by name.
    pub files: Vec<(String, FileContent)>,
    /// Files that could not be read, by format: `file:line: field: reason`.
    pub read_errors: Vec<(Format, String)>,
    /// What the files hold together (or why they do not combine).
    pub inventory: Option<Result<Inventory, String>>,
    /// Grid IDs present in the files.
    pub grids: BTreeSet<u64>,
    /// Replace or add.
    pub target: Option<Target>,
    /// Grid ID typed for each node name.
    pub node_grids: BTreeMap<String, String>,
    /// For a new component: the scenario component whose node names are offered (default the
    /// first modal one).
    pub names_from: Option<String>,
    /// Mass properties typed to override the files'.
    pub mass_override: MassOverride,
    /// FE matrix files (reduced to a superelement on "Apply").
    pub matrices: MatrixFiles,
    /// Why the last "Apply" was refused.
    pub error: Option<String>,
}

/// Mass properties typed in the dialog (text as typed, parsed on "Apply").
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MassOverride {
    /// Whether the typed values replace the files' mass properties.
    pub on: bool,
    /// Mass, kg.
    pub mass_kg: String,
    /// CG x, y, z, m.
    pub cg_m: [String; 3],
    /// Inertia about the CG, kg m²: Ixx, Iyy, Izz, Ixy, Ixz, Iyz (tensor convention, products
    /// with their sign in the tensor).
    pub inertia_kg_m2: [String; 6],
}

/// Labels of the inertia fields, in [`MassOverride::inertia_kg_m2`] order.
pub const INERTIA_LABELS: [&str; 6] = ["Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"];
const CG_LABELS: [&str; 3] = ["CG x", "CG y", "CG z"];

impl MassOverride {
    /// The typed mass properties (`None` when off): mass finite and > 0, CG and inertia
    /// finite (an empty field is 0), the tensor positive definite with the principal moments
    /// obeying the triangle inequality (the checks the scenario validator makes later).
    pub fn properties(&self) -> Result<Option<MassProperties>, String> {
        if !self.on {
            return Ok(None);
        }
        let number = |label: &str, text: &str| -> Result<f64, String> {
            let t = text.trim();
            if t.is_empty() {
                return Ok(0.0);
            }
            t.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("mass override {label}: '{t}' is not a finite number"))
        };
        let mass_kg = number("mass, kg", &self.mass_kg)?;
        if mass_kg <= 0.0 {
            return Err("mass override mass, kg: must be > 0".to_owned());
        }
        let mut cg_m = [0.0; 3];
        for (k, x) in cg_m.iter_mut().enumerate() {
            *x = number(CG_LABELS[k], &self.cg_m[k])?;
        }
        let mut v = [0.0; 6];
        for (k, x) in v.iter_mut().enumerate() {
            *x = number(INERTIA_LABELS[k], &self.inertia_kg_m2[k])?;
        }
        let inertia_kg_m2 = [[v[0], v[3], v[4]], [v[3], v[1], v[5]], [v[4], v[5], v[2]]];
        Ok(Some(MassProperties {
            mass_kg,
            cg_m,
            inertia_kg_m2,
        }))
    }
}

/// Whether a file name is one the import dialog reads (by extension).
pub fn is_import_file(name: &str) -> bool {
    Format::of_name(name).is_some() || import_matrices::is_matrix_name(name)
}

fn read(name: &str, text: &str) -> Result<FileContent, String> {
    let format = Format::of_name(name).ok_or_else(|| format!("{name}: unknown format"))?;
    let content = match format {
        Format::F06 => read_f06_str(name, text).map(|x| FileContent::F06(Box::new(x))),
        Format::Punch => read_pch_str(name, text).map(|x| FileContent::Punch(Box::new(x))),
        Format::Bulk => read_bulk_str(name, text).map(|x| FileContent::Bulk(Box::new(x))),
        Format::Uff => read_uff_str(name, text).map(|x| FileContent::Uff(Box::new(x))),
    };
    content.map_err(|e| e.to_string())
}

fn grids_of(c: &FileContent) -> Vec<u64> {
    match c {
        FileContent::F06(x) => {
            let mut g: Vec<u64> = x.vector_grids.iter().copied().collect();
            if let Some(e) = &x.echo {
                g.extend(e.grids.keys().copied());
            }
            g
        }
        FileContent::Punch(x) => x.grids.iter().copied().collect(),
        FileContent::Bulk(x) => x.grids.keys().copied().collect(),
        FileContent::Uff(x) => x.nodes.keys().copied().collect(),
    }
}

fn format_of(c: &FileContent) -> Format {
    match c {
        FileContent::F06(_) => Format::F06,
        FileContent::Punch(_) => Format::Punch,
        FileContent::Bulk(_) => Format::Bulk,
        FileContent::Uff(_) => Format::Uff,
    }
}

impl ImportDialog {
    /// Whether a CSV belongs to the import: a DOF map or grid file by its header, or any CSV
    /// while the open dialog holds a matrix file.
    pub fn takes_csv(&self, name: &str, text: &str) -> bool {
        import_matrices::is_companion_csv(name, text)
            || (self.open
                && self.matrices.has_matrix()
                && name.to_ascii_lowercase().ends_with(".csv"))
    }

    /// Reads one dropped file into the dialog (a new batch when the dialog was closed; a file
    /// of a format already present, read or refused, replaces that one).
    pub fn add_file(&mut self, name: &str, text: &str) {
        if !self.open {
            *self = Self {
                open: true,
                node_grids: std::mem::take(&mut self.node_grids),
                target: self.target.take(),
                names_from: self.names_from.take(),
                mass_override: std::mem::take(&mut self.mass_override),
                ..Self::default()
            };
        }
        self.error = None;
        if import_matrices::is_matrix_name(name) || name.to_ascii_lowercase().ends_with(".csv") {
            self.matrices.add(name, text);
            self.refresh_grids();
            return;
        }
        let Some(f) = Format::of_name(name) else {
            return;
        };
        self.files.retain(|(_, x)| format_of(x) != f);
        self.read_errors.retain(|(x, _)| *x != f);
        match read(name, text) {
            Ok(c) => self.files.push((name.to_owned(), c)),
            Err(e) => self.read_errors.push((f, e)),
        }
        let contents: Vec<FileContent> = self.files.iter().map(|(_, c)| c.clone()).collect();
        self.refresh_grids();
        self.inventory =
            (!contents.is_empty()).then(|| inventory(&contents).map_err(|e| e.to_string()));
    }

    /// The grid IDs of every file held.
    fn refresh_grids(&mut self) {
        self.grids = self.files.iter().flat_map(|(_, c)| grids_of(c)).collect();
        self.grids.extend(self.matrices.grid_ids());
    }

    fn content(&self, f: Format) -> Option<&FileContent> {
        self.files
            .iter()
            .map(|(_, c)| c)
            .find(|c| format_of(c) == f)
    }

    /// The conversion request for `name`: the typed grid of every node with one.
    pub fn request(&self, name: &str) -> Result<Request, String> {
        let mut nodes = Vec::new();
        for (node, text) in &self.node_grids {
            let text = text.trim();
            if text.is_empty() {
                continue;
            }
            let id: u64 = text
                .parse()
                .map_err(|_| format!("node {node}: '{text}' is not a grid number"))?;
            if !self.grids.contains(&id) {
                return Err(format!("node {node}: grid {id} is not in the files"));
            }
            nodes.push(NodeRequest {
                name: node.clone(),
                id,
            });
        }
        if nodes.is_empty() {
            return Err("type the file's grid ID of at least one node".to_owned());
        }
        Ok(Request {
            name: name.to_owned(),
            nodes,
            // matrix files: a superelement's mass is its reduced M, so the dialog offers no
            // override for them ("mass properties: from the mass matrix") and none is passed
            mass: if self.matrices.has_matrix() {
                None
            } else {
                self.mass_override.properties()?
            },
        })
    }

    /// Converts the files with `req` (NASTRAN when a print file was read, else the universal
    /// file).
    pub fn convert(&self, req: &Request) -> Result<Imported, String> {
        if !self.read_errors.is_empty() {
            let why: Vec<&str> = self.read_errors.iter().map(|(_, e)| e.as_str()).collect();
            return Err(why.join("; "));
        }
        let pch = match self.content(Format::Punch) {
            Some(FileContent::Punch(p)) => Some(p.as_ref()),
            _ => None,
        };
        let bdf = match self.content(Format::Bulk) {
            Some(FileContent::Bulk(b)) => Some(b.as_ref()),
            _ => None,
        };
        match (self.content(Format::F06), self.content(Format::Uff)) {
            (Some(FileContent::F06(f)), _) => from_nastran(f, pch, bdf, req),
            (_, Some(FileContent::Uff(u))) => from_uff(u, req),
            _ => {
                return Err(
                    "a NASTRAN print file (.f06) or a universal file (.unv/.uff) is needed"
                        .to_owned(),
                );
            }
        }
        .map_err(|e| e.to_string())
    }

    /// The scenario with the converted component in place (replacing or added), validated.
    pub fn apply_to(&self, spec: &VehicleSpec) -> Result<(VehicleSpec, Imported), String> {
        let target = self
            .target
            .clone()
            .ok_or_else(|| "choose a component to replace or a new name".to_owned())?;
        let name = match &target {
            Target::Replace(n) | Target::Add(n) => n.trim().to_owned(),
        };
        let req = self.request(&name)?;
        let imported = if self.matrices.is_empty() {
            self.convert(&req)?
        } else {
            self.reduce_matrices(&req)?
        };
        let mut out = spec.clone();
        match &target {
            Target::Replace(_) => {
                let slot = out
                    .components
                    .iter_mut()
                    .find(|c| c.name == name && replaceable(&c.model))
                    .ok_or_else(|| format!("no modal component '{name}' to replace"))?;
                *slot = imported.entry.clone();
            }
            Target::Add(_) => {
                if name.is_empty() || out.components.iter().any(|c| c.name == name) {
                    return Err(format!("'{name}': give a new, unused component name"));
                }
                out.components.push(ComponentEntry {
                    name: name.clone(),
                    model: imported.entry.model.clone(),
                });
            }
        }
        crate::model::validate::validate(&out).map_err(|e| e.to_string())?;
        Ok((out, imported))
    }

    /// The matrix files reduced to a superelement whose nodes are the mapped grids.
    fn reduce_matrices(&self, req: &Request) -> Result<Imported, String> {
        let boundary: Vec<(String, u64)> =
            req.nodes.iter().map(|n| (n.name.clone(), n.id)).collect();
        let c = self.matrices.component(&req.name, &boundary)?;
        let r = &c.reduction.reduction.report;
        let (mass_kg, _, _) = c.mass_properties;
        Ok(Imported {
            entry: c.entry,
            rigid_modes: Vec::new(),
            mass_source: MassSource::None,
            notes: vec![format!(
                "superelement of {} boundary DOFs + {} fixed-interface modes ({}, rigid-body mass {mass_kg:.6e} kg)",
                r.boundary_dofs,
                r.kept_modes,
                if c.free { "free-free" } else { "constrained" }
            )],
        })
    }
}

/// The component kinds an import can replace (the imported ones: modal, superelement).
fn replaceable(c: &ComponentSpec) -> bool {
    matches!(c, ComponentSpec::Modal(_) | ComponentSpec::Superelement(_))
}

/// `text` in glyphs the app's font has: the superscripts of the core's messages spelled out
/// (`Qᵀ` as `Q^T`, `⁻¹` as `^-1`, an arrow as `->`); any other character outside Latin (a file's
/// own text echoed in an error) shown as `?`.
pub fn displayable(text: &str) -> String {
    text.replace('ᵀ', "^T")
        .replace("⁻¹", "^-1")
        .replace('→', "->")
        .chars()
        .map(|c| {
            if (c as u32) < 0x250 || "—–…".contains(c) {
                c
            } else {
                '?'
            }
        })
        .collect()
}

/// Components of the scenario with their node names: the modal ones (which "replace" can
/// take) and all of them (whose node names "add" offers).
fn components_with_nodes(spec: &VehicleSpec, modal_only: bool) -> Vec<(String, Vec<String>)> {
    spec.components
        .iter()
        .filter(|c| !modal_only || replaceable(&c.model))
        .map(|c| {
            (
                c.name.clone(),
                component_node_names(&c.model).into_iter().collect(),
            )
        })
        .collect()
}

/// The node names the dialog offers: the replaced component's, or for a new component those
/// of the component chosen in "node names of" (default the first modal one, else the first).
fn offered_names(
    d: &mut ImportDialog,
    modal: &[(String, Vec<String>)],
    all: &[(String, Vec<String>)],
) -> Vec<String> {
    let find = |list: &[(String, Vec<String>)], n: &str| {
        list.iter().find(|(m, _)| m == n).map(|(_, v)| v.clone())
    };
    match &d.target {
        Some(Target::Replace(n)) => find(modal, n).unwrap_or_default(),
        _ => {
            let stale = d
                .names_from
                .as_deref()
                .is_some_and(|n| find(all, n).is_none());
            if d.names_from.is_none() || stale {
                d.names_from = modal.first().or(all.first()).map(|(n, _)| n.clone());
            }
            d.names_from
                .as_deref()
                .and_then(|n| find(all, n))
                .unwrap_or_default()
        }
    }
}

/// For a new component: which scenario component's node names to map.
fn names_from_ui(ui: &mut egui::Ui, d: &mut ImportDialog, all: &[(String, Vec<String>)]) {
    if !matches!(d.target, Some(Target::Add(_))) {
        return;
    }
    ui.horizontal(|ui| {
        let l = ui.label("node names of").id;
        egui::ComboBox::from_id_salt("import_names_from")
            .selected_text(d.names_from.clone().unwrap_or_default())
            .show_ui(ui, |ui| {
                for (n, _) in all {
                    ui.selectable_value(&mut d.names_from, Some(n.clone()), n);
                }
            })
            .response
            .labelled_by(l);
    });
}

/// The mass-property override: a checkbox, then mass, CG and inertia fields.
fn mass_override_ui(ui: &mut egui::Ui, m: &mut MassOverride) {
    ui.checkbox(&mut m.on, "override the mass properties");
    if !m.on {
        return;
    }
    egui::Grid::new("import_mass_override").show(ui, |ui| {
        let l = ui.label("mass, kg").id;
        ui.add(egui::TextEdit::singleline(&mut m.mass_kg).desired_width(90.0))
            .labelled_by(l);
        ui.end_row();
        for (k, label) in CG_LABELS.iter().enumerate() {
            let l = ui.label(format!("{label}, m")).id;
            ui.add(egui::TextEdit::singleline(&mut m.cg_m[k]).desired_width(90.0))
                .labelled_by(l);
            if k == 2 {
                ui.end_row();
            }
        }
        for (k, label) in INERTIA_LABELS.iter().enumerate() {
            let l = ui.label(format!("{label}, kg m²")).id;
            ui.add(egui::TextEdit::singleline(&mut m.inertia_kg_m2[k]).desired_width(90.0))
                .labelled_by(l);
            if k % 3 == 2 {
                ui.end_row();
            }
        }
    });
}

fn mass_source(s: &MassSource) -> String {
    match s {
        MassSource::Given => "given".to_owned(),
        MassSource::WeightGenerator => "the grid point weight generator".to_owned(),
        MassSource::RigidModes(r) => format!("the rigid-body modes (fit residual {r:.1e})"),
        MassSource::None => "none (constrained model)".to_owned(),
    }
}

/// Applies the dialog to the session as one undo step; a scenario that does not compute is
/// taken back at once (the current model is kept) and the reason shown.
fn apply(app: &mut UamComfortApp) {
    let now = platform::now_ms;
    match app.import.apply_to(&app.session.spec) {
        Ok((spec, imported)) => {
            app.session.commit();
            app.session.spec = spec;
            app.session.commit();
            app.session.refresh(&now);
            if let Some(e) = app.session.error.clone() {
                app.session.undo(&now);
                app.import.error = Some(format!("not applied, the model does not compute: {e}"));
                return;
            }
            let files: Vec<&str> = app.import.files.iter().map(|(n, _)| n.as_str()).collect();
            let mut files = files;
            files.extend(
                [&app.import.matrices.stiffness, &app.import.matrices.mass]
                    .into_iter()
                    .flatten()
                    .map(|(n, _)| n.as_str()),
            );
            let source = if matches!(imported.entry.model, ComponentSpec::Superelement(_)) {
                "the reduced matrices".to_owned()
            } else {
                mass_source(&imported.mass_source)
            };
            app.status = format!(
                "imported '{}' from {} (mass from {source}); Undo restores the previous model",
                imported.entry.name,
                files.join(" + "),
            );
            for n in &imported.notes {
                app.status += &displayable(&format!("; note: {n}"));
            }
            app.import.open = false;
        }
        Err(e) => app.import.error = Some(e),
    }
}

fn contents_ui(ui: &mut egui::Ui, d: &mut ImportDialog) {
    for (name, c) in &d.files {
        ui.label(displayable(&format!("{name}: {}", format_of(c).name())));
    }
    for line in d.matrices.summary() {
        ui.label(displayable(&line));
    }
    for e in &d.matrices.errors {
        ui.colored_label(
            ui.visuals().error_fg_color,
            displayable(&format!("not read: {e}")),
        );
    }
    if d.matrices.has_matrix() {
        ui.horizontal(|ui| {
            let l = ui.label("fixed-interface modes").id;
            ui.add(
                egui::TextEdit::singleline(&mut d.matrices.modes)
                    .desired_width(60.0)
                    .hint_text(import_matrices::DEFAULT_MODES.to_string()),
            )
            .labelled_by(l);
        });
    }
    for (_, e) in &d.read_errors {
        ui.colored_label(
            ui.visuals().error_fg_color,
            displayable(&format!("not read: {e}")),
        );
    }
    match &d.inventory {
        Some(Ok(inv)) => inventory_ui(ui, inv),
        Some(Err(e)) => {
            ui.colored_label(ui.visuals().error_fg_color, displayable(e));
        }
        None => {}
    }
}

fn inventory_ui(ui: &mut egui::Ui, inv: &Inventory) {
    let mut head = format!("{} grids, {} modes", inv.grids, inv.modes.len());
    if inv.roots_without_vectors > 0 {
        head += &format!(" (+{} roots without vectors)", inv.roots_without_vectors);
    }
    ui.label(head);
    egui::ScrollArea::vertical()
        .id_salt("import_modes")
        .max_height(110.0)
        .min_scrolled_height(110.0)
        .show(ui, |ui| {
            egui::Grid::new("import_mode_table")
                .striped(true)
                .show(ui, |ui| {
                    ui.strong("mode");
                    ui.strong("frequency, Hz");
                    ui.strong("generalised mass");
                    ui.end_row();
                    for m in &inv.modes {
                        ui.label(m.mode.to_string());
                        ui.label(format!("{:.4}", m.freq_hz));
                        ui.label(
                            m.generalized_mass
                                .map_or_else(|| "-".to_owned(), |g| format!("{g:.5e}")),
                        );
                        ui.end_row();
                    }
                });
        });
    match &inv.mass {
        Some((m, source)) => {
            ui.label(displayable(&format!(
                "mass {:.6e} kg, CG [{:.4}, {:.4}, {:.4}] m (from {source})",
                m.mass_kg, m.cg_m[0], m.cg_m[1], m.cg_m[2]
            )));
            let i = m.inertia_kg_m2;
            ui.label(format!(
                "inertia about the CG, kg m²: Ixx {:.5e}, Iyy {:.5e}, Izz {:.5e}, Ixy {:.4e}, Ixz {:.4e}, Iyz {:.4e}",
                i[0][0], i[1][1], i[2][2], i[0][1], i[0][2], i[1][2]
            ));
        }
        None => {
            ui.label("no mass properties in the files");
        }
    }
}

fn target_ui(ui: &mut egui::Ui, d: &mut ImportDialog, modal: &[(String, Vec<String>)]) {
    let stale = matches!(&d.target, Some(Target::Replace(n)) if !modal.iter().any(|(m, _)| m == n));
    if d.target.is_none() || stale {
        d.target = Some(match modal.first() {
            Some((n, _)) => Target::Replace(n.clone()),
            None => Target::Add("imported".to_owned()),
        });
    }
    ui.horizontal_wrapped(|ui| {
        for (n, _) in modal {
            let on = d.target == Some(Target::Replace(n.clone()));
            if ui.radio(on, format!("replace {n}")).clicked() {
                d.target = Some(Target::Replace(n.clone()));
            }
        }
        let adding = matches!(d.target, Some(Target::Add(_)));
        if ui.radio(adding, "add a new component").clicked() && !adding {
            d.target = Some(Target::Add("imported".to_owned()));
        }
    });
    if let Some(Target::Add(name)) = &mut d.target {
        ui.horizontal(|ui| {
            let l = ui.label("new component name").id;
            ui.text_edit_singleline(name).labelled_by(l);
        });
    }
}

fn nodes_ui(ui: &mut egui::Ui, d: &mut ImportDialog, names: &[String]) {
    ui.label("file grid of each attachment node (empty: not imported):");
    let list = egui::ScrollArea::vertical()
        .id_salt("import_nodes")
        // tall enough for a typical airframe's attachment nodes (the paper's nine) unscrolled
        .max_height(320.0)
        .min_scrolled_height(150.0)
        .show(ui, |ui| {
            egui::Grid::new("import_node_table").show(ui, |ui| {
                for n in names {
                    let l = ui.label(n).id;
                    let text = d.node_grids.entry(n.clone()).or_default();
                    let field = ui
                        .add(egui::TextEdit::singleline(text).desired_width(80.0))
                        .labelled_by(l);
                    if ui.clip_rect().contains_rect(field.rect) {
                        // Only when in view: a scrolled-away field cannot be clicked.
                        super::hook::mark_widget(ui.ctx(), format!("import_node_{n}"), field.rect);
                    }
                    let t = text.trim();
                    if !t.is_empty() {
                        match t.parse::<u64>() {
                            Ok(id) if d.grids.contains(&id) => ui.label("in the files"),
                            Ok(id) => ui.colored_label(
                                ui.visuals().error_fg_color,
                                format!("grid {id} is not in the files"),
                            ),
                            Err(_) => {
                                ui.colored_label(ui.visuals().error_fg_color, "not a grid number")
                            }
                        };
                    }
                    ui.end_row();
                }
            });
        });
    super::hook::mark_widget(ui.ctx(), "import_nodes", list.inner_rect);
}

/// The import window (shown while files are being imported).
pub fn window(app: &mut UamComfortApp, ctx: &egui::Context) {
    let d = &app.import;
    let inventory = d
        .inventory
        .as_ref()
        .map(|i| i.as_ref().map(|x| (x.grids, x.modes.len())));
    super::hook::publish_panel(
        ctx,
        "import",
        serde_json::json!({
            "open": d.open,
            "files": d.files.iter().map(|(n, _)| n).collect::<Vec<_>>(),
            "read_errors": d.read_errors.iter().map(|(_, e)| e).collect::<Vec<_>>(),
            "grids": inventory.and_then(|i| i.ok()).map(|(g, _)| g),
            "modes": inventory.and_then(|i| i.ok()).map(|(_, m)| m),
            "error": d.error,
        }),
    );
    if !app.import.open {
        return;
    }
    let modal = components_with_nodes(&app.session.spec, true);
    let all = components_with_nodes(&app.session.spec, false);
    let mut open = true;
    let mut apply_now = false;
    // Files arrive one after another (each widens the contents): a window sized to its first
    // contents clipped the node list and Apply below its edge, so it is tall from the start
    // and scrolls when its contents are taller still.
    egui::Window::new("Import")
        .open(&mut open)
        .default_width(520.0)
        .default_height(720.0)
        .vscroll(true)
        .show(ctx, |ui| {
            let d = &mut app.import;
            contents_ui(ui, d);
            ui.separator();
            target_ui(ui, d, &modal);
            names_from_ui(ui, d, &all);
            let names = offered_names(d, &modal, &all);
            if d.matrices.has_matrix() {
                ui.small("mass properties: from the mass matrix (no override for matrix files)");
            } else {
                mass_override_ui(ui, &mut d.mass_override);
            }
            // The buttons and the refusal above the (scrolling) node list: always in view.
            ui.horizontal(|ui| {
                let apply_button = ui.button("Apply import");
                super::hook::mark_widget(ui.ctx(), "import_apply", apply_button.rect);
                apply_now = apply_button.clicked();
                if ui.button("Cancel").clicked() {
                    d.open = false;
                }
            });
            if let Some(e) = &d.error {
                ui.colored_label(
                    ui.visuals().error_fg_color,
                    displayable(&format!("not applied: {e}")),
                );
            }
            nodes_ui(ui, d, &names);
        });
    if !open {
        app.import.open = false;
    }
    if apply_now {
        apply(app);
    }
}
