//! The import dialog: files of another program dropped on the app (NASTRAN `.f06`, `.pch`,
//! `.bdf`/`.dat`, universal files `.unv`/`.uff`) are read with the core's readers
//! ([`crate::import`]); files dropped together (or while the dialog is open) are read together.
//! The dialog shows what they hold (grids, modes with frequency and generalised mass, mass
//! properties and their source), maps file grids to the attachment node names of a component
//! of the scenario, and replaces that modal component or adds a new one through the session's
//! undo history. Nothing is applied unless the conversion succeeds and the resulting scenario
//! validates and computes; otherwise the current model is kept and the reader's
//! `file:line: field: reason` is shown.

use std::collections::{BTreeMap, BTreeSet};

use eframe::egui;

use super::UamComfortApp;
use super::platform;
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
    /// Why the last "Apply" was refused.
    pub error: Option<String>,
}

/// Whether a file name is one the import dialog reads (by extension).
pub fn is_import_file(name: &str) -> bool {
    Format::of_name(name).is_some()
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
    /// Reads one dropped file into the dialog (a new batch when the dialog was closed; a file
    /// of a format already present, read or refused, replaces that one).
    pub fn add_file(&mut self, name: &str, text: &str) {
        if !self.open {
            *self = Self {
                open: true,
                node_grids: std::mem::take(&mut self.node_grids),
                target: self.target.take(),
                ..Self::default()
            };
        }
        self.error = None;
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
        self.grids = contents.iter().flat_map(grids_of).collect();
        self.inventory =
            (!contents.is_empty()).then(|| inventory(&contents).map_err(|e| e.to_string()));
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
            mass: None,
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
        let imported = self.convert(&self.request(&name)?)?;
        let mut out = spec.clone();
        match &target {
            Target::Replace(_) => {
                let slot = out
                    .components
                    .iter_mut()
                    .find(|c| c.name == name && matches!(c.model, ComponentSpec::Modal(_)))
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

/// Modal components of the scenario, with their node names.
fn modal_components(spec: &VehicleSpec) -> Vec<(String, Vec<String>)> {
    spec.components
        .iter()
        .filter(|c| matches!(c.model, ComponentSpec::Modal(_)))
        .map(|c| {
            (
                c.name.clone(),
                component_node_names(&c.model).into_iter().collect(),
            )
        })
        .collect()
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
            app.status = format!(
                "imported '{}' from {} (mass from {}); Undo restores the previous model",
                imported.entry.name,
                files.join(" + "),
                mass_source(&imported.mass_source),
            );
            for n in &imported.notes {
                app.status += &displayable(&format!("; note: {n}"));
            }
            app.import.open = false;
        }
        Err(e) => app.import.error = Some(e),
    }
}

fn contents_ui(ui: &mut egui::Ui, d: &ImportDialog) {
    for (name, c) in &d.files {
        ui.label(displayable(&format!("{name}: {}", format_of(c).name())));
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
        .max_height(150.0)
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
    let modal = modal_components(&app.session.spec);
    let mut open = true;
    let mut apply_now = false;
    egui::Window::new("Import")
        .open(&mut open)
        .default_width(520.0)
        .show(ctx, |ui| {
            let d = &mut app.import;
            contents_ui(ui, d);
            ui.separator();
            target_ui(ui, d, &modal);
            let names: Vec<String> = match &d.target {
                Some(Target::Replace(n)) => modal
                    .iter()
                    .find(|(m, _)| m == n)
                    .map(|(_, v)| v.clone())
                    .unwrap_or_default(),
                _ => modal.first().map(|(_, v)| v.clone()).unwrap_or_default(),
            };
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
