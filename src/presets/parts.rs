//! Building blocks shared by the generated UAM presets ([`super::multicopter`],
//! [`super::lift_cruise`], [`super::tiltrotor`]): beam sections from thin-walled geometry, seats,
//! rotors with their mass, rotary inertia and hub loads. Every number is invented but plausible and
//! is documented, with the reason it was chosen, in `docs/vehicles.md`.
//!
//! # Sections
//! Beams are thin-walled quasi-isotropic carbon/epoxy (E = 60 GPa, G = E/(2(1 + ν)) = 23 GPa with
//! ν = 0.3, ρ = 1550 kg/m³; typical laminate values, e.g. Jones, *Mechanics of Composite
//! Materials*, 2nd ed., ch. 2). A round tube of mean radius r and wall t has `A = 2πrt`,
//! `I = πr³t`, `J = 2πr³t`; a rectangular box of width b (along the chord direction), height h
//! (along the flap direction) and wall t has `A = 2t(b + h)`, `I_flap = t h³/6 + t b h²/2`,
//! `I_chord = t b³/6 + t h b²/2`, and Bredt's torsion constant `J = 4(bh)² t / (2(b + h))`.
//! The mass per length adds a non-structural part (skins, fairings, wiring, interior) to `ρA`; the
//! polar mass moment per length takes that whole mass spread over the section: `m′r²` for a tube,
//! `m′(b² + h²)/12` for a box.
//!
//! # Rotor hub loads (hub frame, peak amplitudes)
//! With `T` the rotor's steady thrust in a flight condition, `R` its radius and Ω its speed:
//! - 1P thrust along `x_h`: a fraction `f_1P` of `T` (dissimilar blades: a 1P hub force needs
//!   blades that differ, Johnson, *Helicopter Theory*, §10.1; edgewise flow raises the blade's
//!   1P lift, Leishman, *Principles of Helicopter Aerodynamics*, ch. 4, so cruise fractions are
//!   larger than hover ones);
//! - 1P in-plane hub moment from the same dissimilarity: the extra thrust `f_1P T` acting at the
//!   blade's centre of lift `0.75 R`, rotating with the blade; in the hub frame a rotating moment
//!   of amplitude M is `M_y = M cos(Ωt − 90°)`, `M_z = M cos(Ωt + 180°)` for a `ccw` rotor (blade
//!   azimuth ψ = Ωt from `y_h` towards `z_h`), `M_y = M cos(Ωt + 90°)` for `cw`;
//! - 1P in-plane force from the residual mass unbalance, `F = m_rot G Ω` (balance grade G,
//!   ISO 21940-11, `e Ω = G`), rotating: `F_y = F cos Ωt`, `F_z = F cos(Ωt ∓ 90°)` (ccw/cw);
//! - blade passage (`N_b`/rev) thrust: a fraction of `T` (the blades passing over the boom or wing
//!   below them; Leishman, ch. 15, rotor–airframe interaction).

use crate::model::components::{
    BeamSpec, DampingSpec, DofSet, FourMassSpec, LumpedNodeSpec, LumpedSpec, Mat3, OccupantSpec,
    PointMassSpec, ReductionSpec, SeatSpec, SectionSpec, StationSpec, Vec3,
};
use crate::model::operation::{HubLoads, OperationSpec, RotorSetting, RotorSpec, Spin};
use crate::model::{ComponentEntry, ComponentSpec, ConnectionSpec, SCENARIO_VERSION, VehicleSpec};

/// Young's modulus of the quasi-isotropic carbon/epoxy laminate, Pa.
pub const CFRP_E_PA: f64 = 60.0e9;
/// Shear modulus, Pa (`E / (2 (1 + 0.3))`).
pub const CFRP_G_PA: f64 = CFRP_E_PA / 2.6;
/// Density, kg/m³.
pub const CFRP_DENSITY_KG_M3: f64 = 1550.0;
/// Standard gravity, m/s².
pub const G_M_S2: f64 = 9.80665;
/// Balance quality grade of the rotors (ISO 21940-11 G 6.3), mm/s.
pub const BALANCE_GRADE_MM_S: f64 = 6.3;
/// Radius of the blade's centre of lift, as a fraction of the rotor radius.
pub const CENTRE_OF_LIFT: f64 = 0.75;

/// A thin-walled round tube (booms, arms).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tube {
    /// Outer diameter, m.
    pub diameter_m: f64,
    /// Wall thickness, m.
    pub wall_m: f64,
    /// Non-structural mass per length (fairing, wiring), kg/m.
    pub nonstructural_kg_m: f64,
}

impl Tube {
    /// The beam section (module notes).
    pub fn section(&self) -> SectionSpec {
        let r = 0.5 * (self.diameter_m - self.wall_m);
        let t = self.wall_m;
        let area = 2.0 * std::f64::consts::PI * r * t;
        let i = std::f64::consts::PI * r.powi(3) * t;
        let m = CFRP_DENSITY_KG_M3 * area + self.nonstructural_kg_m;
        SectionSpec {
            ea_n: CFRP_E_PA * area,
            ei_flap_n_m2: CFRP_E_PA * i,
            ei_chord_n_m2: CFRP_E_PA * i,
            gj_n_m2: CFRP_G_PA * 2.0 * i,
            mass_per_length_kg_m: m,
            polar_inertia_per_length_kg_m: m * r * r,
        }
    }
}

/// A thin-walled rectangular box (fuselage, wing box).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxSection {
    /// Width along the chord direction (`flap × axis`), m.
    pub width_m: f64,
    /// Height along the flap direction, m.
    pub height_m: f64,
    /// Wall thickness, m.
    pub wall_m: f64,
    /// Non-structural mass per length (skins not in the box, floor, interior, systems), kg/m.
    pub nonstructural_kg_m: f64,
}

impl BoxSection {
    /// The beam section (module notes).
    pub fn section(&self) -> SectionSpec {
        let (b, h, t) = (self.width_m, self.height_m, self.wall_m);
        let area = 2.0 * t * (b + h);
        let i_flap = t * h.powi(3) / 6.0 + t * b * h * h / 2.0;
        let i_chord = t * b.powi(3) / 6.0 + t * h * b * b / 2.0;
        let j = 4.0 * (b * h).powi(2) * t / (2.0 * (b + h));
        let m = CFRP_DENSITY_KG_M3 * area + self.nonstructural_kg_m;
        SectionSpec {
            ea_n: CFRP_E_PA * area,
            ei_flap_n_m2: CFRP_E_PA * i_flap,
            ei_chord_n_m2: CFRP_E_PA * i_chord,
            gj_n_m2: CFRP_G_PA * j,
            mass_per_length_kg_m: m,
            polar_inertia_per_length_kg_m: m * (b * b + h * h) / 12.0,
        }
    }
}

/// The paper's seat and cushion (ref. [17]) with a Wan-Schimmels occupant, cushion in series.
pub fn seat(floor_position_m: Vec3) -> SeatSpec {
    SeatSpec::paper_default(floor_position_m)
}

/// One rotor design (motor, rotor, controller).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorDesign {
    /// Number of blades.
    pub blades: u32,
    /// Radius, m.
    pub radius_m: f64,
    /// Mass added at the hub node (motor, controller, hub, blades), kg.
    pub mass_kg: f64,
    /// Blade mass (all blades), kg: the rotating part whose unbalance and inertia count.
    pub blade_mass_kg: f64,
    /// Fraction of the steady thrust in the 1P thrust in hover or axial flight.
    pub one_p_hover: f64,
    /// Fraction of the steady thrust in the 1P thrust in edgewise flow (cruise, transition).
    pub one_p_edgewise: f64,
    /// Fraction of the steady thrust in the blade-passage thrust.
    pub blade_passage: f64,
}

impl RotorDesign {
    /// Polar moment of the blades about the shaft, `m_b R²/3` (slender blades from the axis), kg m².
    pub fn polar_inertia_kg_m2(&self) -> f64 {
        self.blade_mass_kg * self.radius_m * self.radius_m / 3.0
    }

    /// Rotary inertia at the hub in vehicle axes, diagonal, for a shaft along `shaft_axis`
    /// (0 = x, 2 = z): the polar moment about the shaft, half of it about the other two axes
    /// (a thin disc; the motor's own inertia is small and left out).
    pub fn inertia_kg_m2(&self, shaft_axis: usize) -> [f64; 3] {
        let p = self.polar_inertia_kg_m2();
        std::array::from_fn(|k| if k == shaft_axis { p } else { 0.5 * p })
    }

    /// 1P hub loads at steady thrust `thrust_n` and speed `speed_hz` (module notes); `edgewise`
    /// selects the edgewise-flow fraction.
    pub fn loads_1p(&self, thrust_n: f64, speed_hz: f64, spin: Spin, edgewise: bool) -> HubLoads {
        let fraction = if edgewise {
            self.one_p_edgewise
        } else {
            self.one_p_hover
        };
        let thrust_1p = fraction * thrust_n;
        let moment = thrust_1p * CENTRE_OF_LIFT * self.radius_m;
        let omega = 2.0 * std::f64::consts::PI * speed_hz;
        let unbalance = self.blade_mass_kg * BALANCE_GRADE_MM_S * 1e-3 * omega;
        let s = spin.sign();
        round_loads(HubLoads {
            force_n: [thrust_1p, unbalance, unbalance],
            force_phase_deg: [0.0, 0.0, -90.0 * s],
            moment_n_m: [0.0, moment, moment],
            moment_phase_deg: [0.0, -90.0 * s, 180.0],
        })
    }

    /// Blade-passage hub loads at steady thrust `thrust_n`: thrust only.
    pub fn loads_nb(&self, thrust_n: f64) -> HubLoads {
        round_loads(HubLoads::thrust(self.blade_passage * thrust_n))
    }
}

/// Phase of the `k`-th rotor: multiples of the golden angle (137.5°) modulo 360°, so no two rotors
/// of a preset are in phase (independent motor controllers keep no phase relation; a spread is a
/// neutral choice between the worst case, all in phase, and the best, cancelling).
pub fn rotor_phase_deg(k: usize) -> f64 {
    let golden = 180.0 * (3.0 - 5f64.sqrt());
    ((k as f64 * golden) % 360.0 * 10.0).round() / 10.0
}

/// Where a rotor sits and how it turns.
#[derive(Clone, Debug, PartialEq)]
pub struct RotorPlace {
    /// Rotor name.
    pub name: String,
    /// Hub node `"<component>/<node>"`.
    pub node: String,
    /// Group.
    pub group: String,
    /// Sense of rotation.
    pub spin: Spin,
}

/// A rotor of `design` at `place`, with its hover (or the given default) loads.
#[allow(clippy::too_many_arguments)]
pub fn rotor(
    design: &RotorDesign,
    place: RotorPlace,
    index: usize,
    speed_hz: f64,
    thrust_n: f64,
    edgewise: bool,
    shaft_axis: usize,
) -> RotorSpec {
    RotorSpec {
        loads_1p: design.loads_1p(thrust_n, speed_hz, place.spin, edgewise),
        loads_nb: design.loads_nb(thrust_n),
        name: place.name,
        node: place.node,
        group: place.group,
        spin: place.spin,
        blades: design.blades,
        speed_hz,
        phase_deg: rotor_phase_deg(index),
        mass_kg: design.mass_kg,
        inertia_kg_m2: design.inertia_kg_m2(shaft_axis),
    }
}

/// Round to 4 significant digits (the JSON files show invented numbers, not float noise).
pub fn sig4(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let e = x.abs().log10().floor() as i32;
    let f = 10f64.powi(3 - e);
    (x * f).round() / f
}

/// [`sig4`] on every amplitude of a hub load.
pub fn round_loads(l: HubLoads) -> HubLoads {
    HubLoads {
        force_n: l.force_n.map(sig4),
        moment_n_m: l.moment_n_m.map(sig4),
        ..l
    }
}

/// A beam of uniform section through `stations` (name, position), `elements` finite elements per
/// segment, flap direction `flap`, with point masses (label, node, mass kg, offset m, inertia
/// diagonal kg m²); free (no clamps), modal damping `damping_ratio` on the beam's own modes,
/// unreduced (every node physical, so any node can be a rigid slave).
pub fn beam(
    stations: &[(&str, Vec3)],
    sections: Vec<SectionSpec>,
    elements: usize,
    flap: Vec3,
    point_masses: &[(&str, &str, f64, Vec3, Vec3)],
    damping_ratio: f64,
) -> BeamSpec {
    BeamSpec {
        stations: stations
            .iter()
            .map(|(n, p)| StationSpec {
                name: (*n).to_owned(),
                position_m: *p,
            })
            .collect(),
        sections,
        elements_per_segment: elements,
        flap_direction: flap,
        point_masses: point_masses
            .iter()
            .map(|(label, node, m, off, j)| PointMassSpec {
                label: (*label).to_owned(),
                node: (*node).to_owned(),
                mass_kg: *m,
                inertia_kg_m2: diag(*j),
                offset_m: *off,
            })
            .collect(),
        clamps: vec![],
        damping: DampingSpec::Modal {
            ratio: damping_ratio,
        },
        reduction: ReductionSpec::None,
    }
}

/// Flap direction of every preset beam: vehicle +z (the beams lie in horizontal planes).
pub const FLAP_UP: Vec3 = [0.0, 0.0, 1.0];
/// Modal damping ratio of every preset beam's own modes (lightly damped composite structure).
pub const STRUCTURAL_DAMPING_RATIO: f64 = 0.02;

/// A preset airframe beam: [`beam`] with flap direction [`FLAP_UP`] and
/// [`STRUCTURAL_DAMPING_RATIO`], as a component.
pub fn airframe_beam(
    stations: &[(&str, Vec3)],
    sections: Vec<SectionSpec>,
    elements: usize,
    point_masses: &[(&str, &str, f64, Vec3, Vec3)],
) -> ComponentSpec {
    ComponentSpec::Beam(beam(
        stations,
        sections,
        elements,
        FLAP_UP,
        point_masses,
        STRUCTURAL_DAMPING_RATIO,
    ))
}

/// The tail cone of the fixed-wing air taxis' fuselages: 0.8 × 0.9 m, 2.5 mm wall, 12 kg/m
/// non-structural.
pub const TAIL_CONE: BoxSection = BoxSection {
    width_m: 0.8,
    height_m: 0.9,
    wall_m: 0.0025,
    nonstructural_kg_m: 12.0,
};

/// A fixed-wing air taxi's fuselage: a box-beam cabin over the first four segments and a tail
/// cone over the last, along x at height `z_m` through the stations `nose`, `cockpit`, `cabin`,
/// `wing`, `aft`, `tail` (x positions `stations_x_m`); avionics 20 kg at the nose, landing gear
/// 60 kg 0.8 m below the wing station (a 1 × 2 × 0.3 m box), and the tail item.
#[derive(Clone, Debug, PartialEq)]
pub struct Fuselage {
    /// Height of the beam axis, m.
    pub z_m: f64,
    /// x of nose, cockpit, cabin, wing, aft, tail, m.
    pub stations_x_m: [f64; 6],
    /// Cabin box.
    pub cabin: BoxSection,
    /// Tail-cone box.
    pub cone: BoxSection,
    /// What sits at the tail: (label, mass kg, offset m, box edges m).
    pub tail_item: (&'static str, f64, Vec3, [f64; 3]),
}

impl Fuselage {
    /// The beam component (two elements per segment).
    pub fn component(&self) -> ComponentSpec {
        let z = self.z_m;
        let cabin = self.cabin.section();
        let names = ["nose", "cockpit", "cabin", "wing", "aft", "tail"];
        let stations: Vec<(&str, Vec3)> = names
            .iter()
            .zip(self.stations_x_m)
            .map(|(n, x)| (*n, [x, 0.0, z]))
            .collect();
        let (label, mass, offset, [a, b, c]) = self.tail_item;
        airframe_beam(
            &stations,
            vec![
                cabin.clone(),
                cabin.clone(),
                cabin.clone(),
                cabin,
                self.cone.section(),
            ],
            2,
            &[
                ("avionics", "nose", 20.0, [0.0; 3], [0.0; 3]),
                (
                    "landing_gear",
                    "wing",
                    60.0,
                    [0.0, 0.0, -0.8],
                    box_inertia(60.0, 1.0, 2.0, 0.3),
                ),
                (label, "tail", mass, offset, box_inertia(mass, a, b, c)),
            ],
        )
    }
}

/// A wing half of one box section from the centre line (y = 0, station `root`) through the
/// station `mid = (name, y)` to the `tip` at `half_span_m`, at `(x_m, sy · y, z_m)` (`sy` = ±1
/// for the left or right half); three elements per segment.
pub fn wing_half(
    x_m: f64,
    z_m: f64,
    sy: f64,
    mid: (&str, f64),
    half_span_m: f64,
    section: BoxSection,
) -> ComponentSpec {
    let at = |y: f64| [x_m, sy * y, z_m];
    let sec = section.section();
    airframe_beam(
        &[
            ("root", at(0.0)),
            (mid.0, at(mid.1)),
            ("tip", at(half_span_m)),
        ],
        vec![sec.clone(), sec],
        3,
        &[],
    )
}

/// The rotors of `design` at `places` (in order; the index sets the phase), each at `speed_hz`
/// with the axial-flow loads of `thrust_n`, shaft along the hub's x.
pub fn rotors_at(
    design: &RotorDesign,
    places: Vec<RotorPlace>,
    speed_hz: f64,
    thrust_n: f64,
) -> Vec<RotorSpec> {
    places
        .into_iter()
        .enumerate()
        .map(|(i, p)| rotor(design, p, i, speed_hz, thrust_n, false, 2))
        .collect()
}

/// A flight condition's settings for `rotors` of `design`: the edgewise-flow 1P and the
/// blade-passage loads of `thrust_n` at `speed_hz`; the speed itself is set when `set_speed`.
pub fn edgewise_settings<'a>(
    design: &RotorDesign,
    rotors: impl IntoIterator<Item = &'a RotorSpec>,
    thrust_n: f64,
    speed_hz: f64,
    set_speed: bool,
) -> Vec<RotorSetting> {
    rotors
        .into_iter()
        .map(|r| RotorSetting {
            select: r.name.clone(),
            speed_hz: set_speed.then_some(speed_hz),
            loads_1p: Some(design.loads_1p(thrust_n, speed_hz, r.spin, true)),
            loads_nb: Some(design.loads_nb(thrust_n)),
            ..RotorSetting::default()
        })
        .collect()
}

/// Alternating senses of rotation: ccw when `a + b` is even, cw otherwise (neighbours along an
/// arm or boom and across the vehicle turn opposite ways).
pub fn alternating_spin(a: usize, b: usize) -> Spin {
    if (a + b).is_multiple_of(2) {
        Spin::Ccw
    } else {
        Spin::Cw
    }
}

/// A diagonal 3×3 matrix.
pub fn diag(d: Vec3) -> Mat3 {
    [[d[0], 0.0, 0.0], [0.0, d[1], 0.0], [0.0, 0.0, d[2]]]
}

/// Inertia diagonal of a uniform box of mass `m` and edges `a` (x), `b` (y), `c` (z), kg m².
pub fn box_inertia(m: f64, a: f64, b: f64, c: f64) -> Vec3 {
    [
        m * (b * b + c * c) / 12.0,
        m * (a * a + c * c) / 12.0,
        m * (a * a + b * b) / 12.0,
    ]
}

/// A one-node lumped component (a battery pack, a payload): 6 DOFs, mass and inertia.
pub fn lumped_mass(node: &str, position_m: Vec3, mass_kg: f64, inertia_diag: Vec3) -> LumpedSpec {
    LumpedSpec {
        nodes: vec![LumpedNodeSpec {
            name: node.to_owned(),
            position_m,
            dofs: DofSet::All,
            mass_kg,
            inertia_kg_m2: diag(inertia_diag),
            carrier: None,
            part: None,
        }],
        elements: vec![],
    }
}

/// Collects the components, connections and outputs of a vehicle.
#[derive(Default)]
pub struct Vehicle {
    components: Vec<ComponentEntry>,
    connections: Vec<ConnectionSpec>,
    outputs: Vec<String>,
}

impl Vehicle {
    /// Adds a component.
    pub fn add(&mut self, name: &str, model: ComponentSpec) {
        self.components.push(ComponentEntry {
            name: name.to_owned(),
            model,
        });
    }

    /// Mass of the components added so far ([`component_mass`]), kg.
    pub fn mass_kg(&self) -> f64 {
        self.components
            .iter()
            .map(|c| component_mass(&c.model))
            .sum()
    }

    /// `slave` follows `master` rigidly (with the offset between them).
    pub fn attach(&mut self, master: &str, slave: &str) {
        self.connections.push(ConnectionSpec::Rigid {
            master: master.to_owned(),
            slave: slave.to_owned(),
        });
    }

    /// A battery pack: a one-node lumped component `battery` (node `pack`, a uniform box of
    /// `edges_m`) at `position_m`, attached rigidly to the structure node `master`.
    pub fn battery(&mut self, master: &str, position_m: Vec3, mass_kg: f64, edges_m: [f64; 3]) {
        let [a, b, c] = edges_m;
        let pack = lumped_mass("pack", position_m, mass_kg, box_inertia(mass_kg, a, b, c));
        self.add("battery", ComponentSpec::Lumped(pack));
        self.attach(master, "battery/pack");
    }

    /// A seat component `name` (paper seat, cushion, Wan-Schimmels occupant) whose floor node at
    /// `floor_m` follows the structure node `master` rigidly; outputs seat pad and floor x, y, z
    /// and head z.
    pub fn seat(&mut self, name: &str, master: &str, floor_m: Vec3) {
        self.add(name, ComponentSpec::Seat(seat(floor_m)));
        self.attach(master, &format!("{name}/floor"));
        for node in ["seat_pad", "floor"] {
            for d in ["ux", "uy", "uz"] {
                self.outputs.push(format!("{name}/{node}/{d}"));
            }
        }
        self.outputs.push(format!("{name}/head/uz"));
    }

    /// The scenario; inputs: every rotor hub's fx, fy, fz (once per distinct hub).
    pub fn finish(self, title: &str, operation: OperationSpec) -> VehicleSpec {
        let mut inputs: Vec<String> = Vec::new();
        for r in &operation.rotors {
            for f in ["fx", "fy", "fz"] {
                let name = format!("{}/{f}", r.node);
                if !inputs.contains(&name) {
                    inputs.push(name);
                }
            }
        }
        VehicleSpec {
            version: SCENARIO_VERSION,
            title: title.to_owned(),
            components: self.components,
            connections: self.connections,
            bases: vec![],
            inputs,
            outputs: self.outputs,
            operation: Some(operation),
            migrated_from: None,
        }
    }
}

/// Mass of each component of a vehicle and of each rotor, from the scenario's numbers (beams:
/// `Σ m′ L` plus point masses; lumped: node masses; seats: seat plus occupant; rotors: `mass_kg`),
/// in scenario order: `(name, kg)`.
pub fn mass_breakdown(spec: &VehicleSpec) -> Vec<(String, f64)> {
    let mut out: Vec<(String, f64)> = spec
        .components
        .iter()
        .map(|c| (c.name.clone(), component_mass(&c.model)))
        .collect();
    for r in spec.operation.iter().flat_map(|o| &o.rotors) {
        out.push((format!("rotor {}", r.name), r.mass_kg));
    }
    out
}

/// Mass of one component from its numbers (see [`mass_breakdown`]), kg.
pub fn component_mass(model: &ComponentSpec) -> f64 {
    match model {
        ComponentSpec::Beam(b) => {
            let length: f64 = b
                .stations
                .windows(2)
                .zip(&b.sections)
                .map(|(w, s)| {
                    let d: f64 = (0..3)
                        .map(|k| (w[1].position_m[k] - w[0].position_m[k]).powi(2))
                        .sum();
                    s.mass_per_length_kg_m * d.sqrt()
                })
                .sum();
            length + b.point_masses.iter().map(|p| p.mass_kg).sum::<f64>()
        }
        ComponentSpec::Lumped(l) => l.nodes.iter().map(|n| n.mass_kg).sum(),
        ComponentSpec::Modal(m) => m.mass_kg,
        ComponentSpec::Superelement(s) => crate::dynamics::superelement::rigid_mass_properties(s).0,
        ComponentSpec::Seat(s) => {
            s.seat_mass_kg
                + match &s.occupant {
                    OccupantSpec::WanSchimmels => FourMassSpec::table3().masses_kg.iter().sum(),
                    // Boileau & Rakheja 1998 (J. Sound Vib.)
                    OccupantSpec::BoileauRakheja => 12.78 + 8.62 + 28.49 + 5.31,
                    OccupantSpec::Rigid { mass_kg } => *mass_kg,
                    OccupantSpec::FourMass(f) => f.masses_kg.iter().sum(),
                }
        }
    }
}

/// Total mass of a vehicle from [`mass_breakdown`], kg.
pub fn total_mass_kg(spec: &VehicleSpec) -> f64 {
    mass_breakdown(spec).iter().map(|(_, m)| m).sum()
}
