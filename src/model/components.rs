//! Component specifications: serde types a scenario file uses to describe the parts of a vehicle.
//! All quantities SI, positions in the vehicle frame (x forward, y left, z up), m.
//! See `docs/scenario.md` for the typed reference.

use serde::{Deserialize, Serialize};

/// A 3-vector (m, or a direction).
pub type Vec3 = [f64; 3];
/// A 3×3 matrix, row-major (e.g. an inertia tensor, kg m²).
pub type Mat3 = [[f64; 3]; 3];

fn zero_mat3() -> Mat3 {
    [[0.0; 3]; 3]
}
fn default_elements_per_segment() -> usize {
    4
}
fn default_one() -> f64 {
    1.0
}
fn is_zero_mat3(m: &Mat3) -> bool {
    m.iter().flatten().all(|&x| x == 0.0)
}
fn is_zero_vec3(v: &Vec3) -> bool {
    v.iter().all(|&x| x == 0.0)
}

/// A mode shape as a map that refuses a node given twice (serde's map would keep the later value
/// silently; RFC 8259 §4: "the names within an object SHOULD be unique").
fn unique_shape<'de, D: serde::Deserializer<'de>>(
    d: D,
) -> Result<std::collections::BTreeMap<String, [f64; 6]>, D::Error> {
    struct Shape;
    impl<'de> serde::de::Visitor<'de> for Shape {
        type Value = std::collections::BTreeMap<String, [f64; 6]>;
        fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            f.write_str("a map from node name to [ux, uy, uz, rx, ry, rz]")
        }
        fn visit_map<A: serde::de::MapAccess<'de>>(
            self,
            mut a: A,
        ) -> Result<Self::Value, A::Error> {
            let mut m = std::collections::BTreeMap::new();
            while let Some((k, v)) = a.next_entry::<String, [f64; 6]>()? {
                if m.contains_key(&k) {
                    return Err(serde::de::Error::custom(format!(
                        "node '{k}' given twice in a mode shape (which value is meant?)"
                    )));
                }
                m.insert(k, v);
            }
            Ok(m)
        }
    }
    d.deserialize_map(Shape)
}

/// A named station along a beam; the beam axis runs through the stations in order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StationSpec {
    /// Node name, unique within the component (e.g. "root", "engine", "tip").
    pub name: String,
    /// Position, m.
    pub position_m: Vec3,
}

/// Uniform section properties of one beam segment (between two consecutive stations).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionSpec {
    /// Axial stiffness EA, N.
    pub ea_n: f64,
    /// Out-of-plane ("flap") bending stiffness, displacement along the flap direction, N m².
    pub ei_flap_n_m2: f64,
    /// Chordwise bending stiffness, displacement along the chord direction, N m².
    pub ei_chord_n_m2: f64,
    /// Torsional stiffness GJ, N m².
    pub gj_n_m2: f64,
    /// Mass per length m′, kg/m.
    pub mass_per_length_kg_m: f64,
    /// Polar mass moment of inertia per length ρJ about the beam axis, kg m²/m.
    pub polar_inertia_per_length_kg_m: f64,
}

/// A rigid point mass attached to a node (an engine), with rotary inertia about its own CG.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointMassSpec {
    /// Body-part label for energy shares (e.g. "engine").
    pub label: String,
    /// Node it is attached to.
    pub node: String,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Inertia tensor about its own CG in the vehicle frame, kg m².
    #[serde(default = "zero_mat3", skip_serializing_if = "is_zero_mat3")]
    pub inertia_kg_m2: Mat3,
    /// Offset of its CG from the node, m (rigid offset).
    #[serde(default, skip_serializing_if = "is_zero_vec3")]
    pub offset_m: Vec3,
}

/// Damping of a component.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum DampingSpec {
    /// No damping.
    #[default]
    None,
    /// `C = α M + β K` of the component.
    Rayleigh {
        /// α, 1/s.
        alpha_per_s: f64,
        /// β, s.
        beta_s: f64,
    },
    /// Modal damping ratio on the component's (fixed-interface) modes: `c_q = 2 ζ ω_q`.
    Modal {
        /// ζ (dimensionless).
        ratio: f64,
    },
}

/// How a component is reduced before assembly.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ReductionSpec {
    /// Keep every physical DOF.
    #[default]
    None,
    /// Craig-Bampton: boundary nodes kept physical (6 DOF each), fixed-interface modes below
    /// `cutoff_hz` and/or the first `modes` of them kept (both given: the smaller set; neither:
    /// Guyan, no modes).
    CraigBampton {
        /// Boundary node names.
        boundary: Vec<String>,
        /// Number of fixed-interface modes kept.
        #[serde(default)]
        modes: Option<usize>,
        /// Keep the fixed-interface modes below this frequency, Hz.
        #[serde(default)]
        cutoff_hz: Option<f64>,
    },
}

/// A 3-D Euler-Bernoulli beam with piecewise-uniform sections.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeamSpec {
    /// Stations (named nodes) in order along the axis, at least two.
    pub stations: Vec<StationSpec>,
    /// One section per segment: `sections.len() == stations.len() − 1`.
    pub sections: Vec<SectionSpec>,
    /// Finite elements per segment (interior nodes are named `"<station>.<k>"`).
    #[serde(default = "default_elements_per_segment")]
    pub elements_per_segment: usize,
    /// Reference direction of the flap (out-of-plane) displacement; orthogonalised against the
    /// axis. Chord direction = flap × axis.
    pub flap_direction: Vec3,
    /// Point masses (engines).
    #[serde(default)]
    pub point_masses: Vec<PointMassSpec>,
    /// Station names clamped (all six DOFs fixed to ground).
    #[serde(default)]
    pub clamps: Vec<String>,
    /// Damping.
    #[serde(default)]
    pub damping: DampingSpec,
    /// Reduction.
    #[serde(default)]
    pub reduction: ReductionSpec,
}

/// One node of a modal component.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalNodeSpec {
    /// Node name.
    pub name: String,
    /// Position, m.
    pub position_m: Vec3,
}

/// One elastic mode of a modal component.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ElasticModeSpec {
    /// Natural frequency, Hz (> 0).
    pub freq_hz: f64,
    /// Modal mass `φᵀ M φ` of the shape as given, kg (1 for mass-normalised shapes).
    #[serde(default = "default_one")]
    pub modal_mass_kg: f64,
    /// Modal damping ratio ζ.
    #[serde(default)]
    pub damping_ratio: f64,
    /// Shape at the nodes: node name → `[ux, uy, uz, rx, ry, rz]`; nodes not listed have zero;
    /// a node listed twice is an error.
    #[serde(default, deserialize_with = "unique_shape")]
    pub shape: std::collections::BTreeMap<String, [f64; 6]>,
}

/// A modal model as an FE code exports it (a NASTRAN airframe).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalSpec {
    /// Free-free (6 rigid-body coordinates at `reference_point_m`) or constrained (grounded: only
    /// the elastic modes).
    #[serde(default = "default_true")]
    pub free: bool,
    /// Total mass, kg.
    pub mass_kg: f64,
    /// Centre of gravity, m.
    pub cg_m: Vec3,
    /// Inertia tensor about the CG, vehicle axes, kg m² (positive products convention:
    /// `I = ∫ (|r|² 1 − r rᵀ) dm`).
    pub inertia_kg_m2: Mat3,
    /// Reference point of the rigid-body coordinates, m (default: the CG).
    #[serde(default)]
    pub reference_point_m: Option<Vec3>,
    /// Named nodes.
    pub nodes: Vec<ModalNodeSpec>,
    /// Elastic modes.
    #[serde(default)]
    pub modes: Vec<ElasticModeSpec>,
}
fn default_true() -> bool {
    true
}

/// Which DOFs a lumped node has.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DofSet {
    /// All six.
    #[default]
    All,
    /// Only the three translations.
    Translations,
    /// Only vertical translation uz (the other five follow the carrier node rigidly).
    Z,
}

/// A node of a lumped network.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LumpedNodeSpec {
    /// Node name.
    pub name: String,
    /// Position, m.
    pub position_m: Vec3,
    /// Active DOFs.
    #[serde(default)]
    pub dofs: DofSet,
    /// Mass, kg (0: a massless node, exact).
    #[serde(default)]
    pub mass_kg: f64,
    /// Rotary inertia about the node, vehicle axes, kg m² (needs rotational DOFs or a carrier).
    #[serde(default = "zero_mat3", skip_serializing_if = "is_zero_mat3")]
    pub inertia_kg_m2: Mat3,
    /// Node whose rigid motion the inactive DOFs follow (within the component).
    #[serde(default)]
    pub carrier: Option<String>,
    /// Body-part label for energy shares (default: the node name if it has mass).
    #[serde(default)]
    pub part: Option<String>,
}

/// A spring-damper element of a lumped network (`b` absent: to ground).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ElementSpec {
    /// Translational spring-damper on the relative displacement `u_b − u_a`, along `axis` (unit
    /// vector) or, without an axis, isotropic in 3-D.
    Translational {
        /// First node.
        a: String,
        /// Second node (absent: ground).
        #[serde(default)]
        b: Option<String>,
        /// Axis; absent: all three directions.
        #[serde(default)]
        axis: Option<Vec3>,
        /// Stiffness, N/m.
        stiffness_n_m: f64,
        /// Damping, N s/m.
        #[serde(default)]
        damping_n_s_m: f64,
    },
    /// Rotational spring-damper on the relative rotation, about `axis` or isotropic.
    Rotational {
        /// First node.
        a: String,
        /// Second node (absent: ground).
        #[serde(default)]
        b: Option<String>,
        /// Axis; absent: all three.
        #[serde(default)]
        axis: Option<Vec3>,
        /// Stiffness, N m/rad.
        stiffness_n_m_rad: f64,
        /// Damping, N m s/rad.
        #[serde(default)]
        damping_n_m_s_rad: f64,
    },
    /// Rigid link: the active DOFs of `slave` follow `master` rigidly (with the offset between
    /// their positions); a transformation, not a stiff spring.
    Rigid {
        /// Master node.
        master: String,
        /// Slave node.
        slave: String,
    },
}

/// A lumped network: point masses, massless nodes, spring-dampers, rigid links.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LumpedSpec {
    /// Nodes.
    pub nodes: Vec<LumpedNodeSpec>,
    /// Elements.
    #[serde(default)]
    pub elements: Vec<ElementSpec>,
}

/// How the massless cushion meets the occupant (the paper gives the cushion, not its topology).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CushionTopology {
    /// seat —cushion— massless contact node (the seat pad) —k1/c1— pelvis.
    #[default]
    Series,
    /// seat —cushion— pelvis (the cushion replaces k1/c1).
    Replace,
    /// seat —(cushion ∥ k1/c1)— pelvis.
    Parallel,
}

/// Occupant model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum OccupantSpec {
    /// Wan & Schimmels (1995) 4-DOF, the paper's Table 3 values.
    WanSchimmels,
    /// Boileau & Rakheja (1998) 4-DOF chain (values unverified, documented defaults).
    BoileauRakheja,
    /// A rigid mass sitting on the cushion.
    Rigid {
        /// Mass, kg.
        mass_kg: f64,
    },
    /// The Wan-Schimmels topology with its parameters given (defaults: the paper's Table 3), for
    /// what-if studies of the body model.
    FourMass(FourMassSpec),
}

/// Parameters of the Wan-Schimmels 4-DOF occupant (pelvis, viscera, chest, head; the contact
/// link k1/c1 to the seat pad; links pelvis–viscera, viscera–chest, chest–head, pelvis–chest).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FourMassSpec {
    /// Masses pelvis, viscera, chest, head, kg (Table 3: 36, 5.5, 15, 4.17).
    pub masses_kg: [f64; 4],
    /// Contact stiffness k1, N/m (49 341.6).
    pub k1_n_m: f64,
    /// Contact damping c1, N s/m (2475).
    pub c1_n_s_m: f64,
    /// Link stiffnesses pelvis–viscera, viscera–chest, chest–head, pelvis–chest, N/m
    /// (20 000, 10 000, 134 400, 192 000).
    pub links_k_n_m: [f64; 4],
    /// Link dampings in the same order, N s/m (330, 200, 250, 909.09).
    pub links_c_n_s_m: [f64; 4],
}

impl FourMassSpec {
    /// The paper's Table 3 (Wan & Schimmels 1995).
    pub fn table3() -> Self {
        Self {
            masses_kg: [36.0, 5.5, 15.0, 4.17],
            k1_n_m: 49_341.6,
            c1_n_s_m: 2475.0,
            links_k_n_m: [20_000.0, 10_000.0, 134_400.0, 192_000.0],
            links_c_n_s_m: [330.0, 200.0, 250.0, 909.09],
        }
    }

    /// Every parameter with its field name, for validation.
    pub fn fields(&self) -> Vec<(String, f64)> {
        let mut v = Vec::new();
        for (i, m) in self.masses_kg.iter().enumerate() {
            v.push((format!("masses_kg[{i}]"), *m));
        }
        v.push(("k1_n_m".to_owned(), self.k1_n_m));
        v.push(("c1_n_s_m".to_owned(), self.c1_n_s_m));
        for i in 0..4 {
            v.push((format!("links_k_n_m[{i}]"), self.links_k_n_m[i]));
            v.push((format!("links_c_n_s_m[{i}]"), self.links_c_n_s_m[i]));
        }
        v
    }
}

/// Seat mass on a spring-damper from the floor, massless cushion, occupant.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeatSpec {
    /// Floor attachment point (node "floor"), m.
    pub floor_position_m: Vec3,
    /// Seat mass, kg (13.5).
    pub seat_mass_kg: f64,
    /// Seat suspension stiffness, N/m (22 600).
    pub seat_stiffness_n_m: f64,
    /// Seat suspension damping, N s/m (750).
    pub seat_damping_n_s_m: f64,
    /// Cushion stiffness, N/m (37 700).
    pub cushion_stiffness_n_m: f64,
    /// Cushion damping, N s/m (159).
    pub cushion_damping_n_s_m: f64,
    /// Cushion topology.
    #[serde(default)]
    pub cushion_topology: CushionTopology,
    /// Occupant.
    pub occupant: OccupantSpec,
}

impl SeatSpec {
    /// The paper's seat (ref. [17]) and cushion with a Wan-Schimmels occupant, cushion in series.
    pub fn paper_default(floor_position_m: Vec3) -> Self {
        Self {
            floor_position_m,
            seat_mass_kg: 13.5,
            seat_stiffness_n_m: 22_600.0,
            seat_damping_n_s_m: 750.0,
            cushion_stiffness_n_m: 37_700.0,
            cushion_damping_n_s_m: 159.0,
            cushion_topology: CushionTopology::Series,
            occupant: OccupantSpec::WanSchimmels,
        }
    }
}

/// A Craig-Bampton superelement: reduced stiffness and mass matrices in the coordinates
/// `[x_b; q]` — the six physical DOFs `[ux, uy, uz, rx, ry, rz]` of each boundary node, in the
/// order of `nodes` (node `i` owns coordinates `6i … 6i + 5`), then the generalized
/// (fixed-interface modal) coordinates `q`. `K_r = Tᵀ K T`, `M_r = Tᵀ M T` with
/// `T = [I 0; Ψ Φ]` (Craig & Bampton, AIAA J. 6(7), 1968), as `uam-comfort import matrices`
/// writes them; any exact reduction to the boundary DOFs plus generalized coordinates (a
/// NASTRAN superelement's `KAA`/`MAA`) has this form. Free-free or constrained: the matrices
/// say which.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuperelementSpec {
    /// Boundary nodes, six coordinates each, at least one.
    pub nodes: Vec<ModalNodeSpec>,
    /// Reduced stiffness `K_r`, `n × n` rows (`n = 6 n_b + n_q`), symmetric, N/m, N/rad, N m/rad
    /// (generalized coordinates: as the reduction scaled them, mass-normalised fixed-interface
    /// modes give `K_qq = diag(ω²)`).
    pub stiffness: Vec<Vec<f64>>,
    /// Reduced mass `M_r`, `n × n` rows, symmetric, kg, kg m, kg m² (`M_qq = I` for
    /// mass-normalised fixed-interface modes).
    pub mass: Vec<Vec<f64>>,
    /// Damping: Rayleigh on `(K_r, M_r)`, or modal ζ on the generalized coordinates
    /// (`c_jj = 2 ζ √(k_jj m_jj)`, i.e. `2 ζ ω_j` for mass-normalised fixed-interface modes).
    #[serde(default)]
    pub damping: DampingSpec,
}
