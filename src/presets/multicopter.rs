//! A two-seat multicopter air taxi (EHang-class): a cabin, four arms in an X at roof height with
//! two lift rotors each (eight rotors, alternating spin), a battery under the floor, a pilot and a
//! passenger side by side. Invented but plausible numbers; each is documented with its reason in
//! `docs/vehicles.md` ("Multicopter").
//!
//! Structure (all beams unreduced, so every node is physical): `cabin` (box beam along x), four
//! `arm_*` tubes rigidly attached to cabin stations at roof height, `battery` (a lumped mass)
//! rigidly attached under the floor. Rotors: `RotorSpec` masses at the arm nodes (`inner`, `tip`).

use super::PresetError;
use super::parts::{
    BoxSection, G_M_S2, RotorDesign, RotorPlace, Tube, Vehicle, airframe_beam, alternating_spin,
    box_inertia, edgewise_settings, rotors_at, sig4,
};
use crate::model::ComponentSpec;
use crate::model::VehicleSpec;
use crate::model::operation::{AnalysisSpec, FlightSpec, OperationSpec};

/// File name of the preset.
pub const FILE: &str = "multicopter.json";
/// Cabin beam axis height, m.
pub const CABIN_AXIS_Z_M: f64 = 0.9;
/// Arm root height (cabin roof), m.
pub const ARM_Z_M: f64 = 1.7;
/// Arm root stations along x (front, rear), m, and lateral offset of the roots, m.
pub const ARM_ROOT_X_M: f64 = 0.55;
/// Lateral offset of the arm roots, m.
pub const ARM_ROOT_Y_M: f64 = 0.6;
/// Distance from the arm root to the inner rotor and to the tip rotor along the arm, m.
pub const ARM_ROTOR_AT_M: [f64; 2] = [1.5, 3.1];
/// Hover rotor speed, Hz (tip speed 2π · 26 · 0.8 = 131 m/s).
pub const HOVER_SPEED_HZ: f64 = 26.0;
/// Cruise rotor speed, Hz (slightly more thrust, edgewise flow).
pub const CRUISE_SPEED_HZ: f64 = 26.5;
/// Cruise thrust-axis incidence, degrees (module notes in `docs/vehicles.md`).
pub const CRUISE_INCIDENCE_DEG: f64 = 85.0;

/// The lift rotor: 2 blades, 1.6 m diameter; motor 7 kg, controller 1.5 kg, hub and blades
/// 2.5 kg (blades 2 kg).
pub fn rotor_design() -> RotorDesign {
    RotorDesign {
        blades: 2,
        radius_m: 0.8,
        mass_kg: 11.0,
        blade_mass_kg: 2.0,
        one_p_hover: 0.02,
        one_p_edgewise: 0.04,
        blade_passage: 0.01,
    }
}

/// The cabin: a 1.5 m wide, 1.4 m high composite box (2.5 mm wall; 30 kg/m of canopy, doors,
/// floor and interior), nose avionics 15 kg, skids 25 kg below the centre.
fn cabin() -> ComponentSpec {
    let z = CABIN_AXIS_Z_M;
    let sec = BoxSection {
        width_m: 1.5,
        height_m: 1.4,
        wall_m: 0.0025,
        nonstructural_kg_m: 30.0,
    }
    .section();
    airframe_beam(
        &[
            ("nose", [1.6, 0.0, z]),
            ("front", [ARM_ROOT_X_M, 0.0, z]),
            ("centre", [0.0, 0.0, z]),
            ("rear", [-ARM_ROOT_X_M, 0.0, z]),
            ("tail", [-1.6, 0.0, z]),
        ],
        vec![sec; 4],
        2,
        &[
            ("avionics", "nose", 15.0, [0.0; 3], [0.0; 3]),
            (
                "skids",
                "centre",
                25.0,
                [0.0, 0.0, -0.8],
                box_inertia(25.0, 2.4, 1.8, 0.3),
            ),
        ],
    )
}

/// Arm `name` from its root at `(sx · ARM_ROOT_X_M, sy · ARM_ROOT_Y_M, ARM_Z_M)` outwards at 45°:
/// a 160 mm composite tube, 3 mm wall, 1.5 kg/m of fairing and wiring.
fn arm(sx: f64, sy: f64) -> ComponentSpec {
    let root = [sx * ARM_ROOT_X_M, sy * ARM_ROOT_Y_M, ARM_Z_M];
    let d = std::f64::consts::FRAC_1_SQRT_2;
    let at = |s: f64| [root[0] + sx * d * s, root[1] + sy * d * s, ARM_Z_M];
    let sec = Tube {
        diameter_m: 0.16,
        wall_m: 0.003,
        nonstructural_kg_m: 1.5,
    }
    .section();
    airframe_beam(
        &[
            ("root", root),
            ("inner", at(ARM_ROTOR_AT_M[0])),
            ("tip", at(ARM_ROTOR_AT_M[1])),
        ],
        vec![sec; 2],
        2,
        &[],
    )
}

/// The arms: (component, x sign, y sign, cabin station), front-left first, clockwise seen from
/// above.
const ARMS: [(&str, f64, f64, &str); 4] = [
    ("arm_front_left", 1.0, 1.0, "front"),
    ("arm_front_right", 1.0, -1.0, "front"),
    ("arm_rear_right", -1.0, -1.0, "rear"),
    ("arm_rear_left", -1.0, 1.0, "rear"),
];

/// The multicopter preset.
pub fn vehicle() -> Result<VehicleSpec, PresetError> {
    let mut v = Vehicle::default();
    v.add("cabin", cabin());
    for (name, sx, sy, station) in ARMS {
        v.add(name, arm(sx, sy));
        v.attach(&format!("cabin/{station}"), &format!("{name}/root"));
    }
    // 160 kg pack, 1.2 × 1.0 × 0.2 m, under the floor at the centre
    v.battery("cabin/centre", [0.0, 0.0, 0.15], 160.0, [1.2, 1.0, 0.2]);
    v.seat("pilot", "cabin/front", [ARM_ROOT_X_M, 0.38, 0.3]);
    v.seat("passenger", "cabin/front", [ARM_ROOT_X_M, -0.38, 0.3]);

    let design = rotor_design();
    let mut places = Vec::new();
    for (a, (name, _, _, _)) in ARMS.iter().enumerate() {
        for (k, node) in ["inner", "tip"].iter().enumerate() {
            // neighbours turn opposite ways: along each arm and from arm to arm
            let short = name.trim_start_matches("arm_");
            places.push(RotorPlace {
                name: format!("{short}_{node}"),
                node: format!("{name}/{node}"),
                group: "lift".to_owned(),
                spin: alternating_spin(a, k),
            });
        }
    }
    // hover thrust per rotor: the weight shared by eight rotors (the rotors' own mass included)
    let n = places.len() as f64;
    let hover_thrust = sig4((v.mass_kg() + n * design.mass_kg) * G_M_S2 / n);
    // level cruise: the vertical component of the thrust still carries the weight
    let cruise_thrust = sig4(hover_thrust / CRUISE_INCIDENCE_DEG.to_radians().sin());
    let rotors = rotors_at(&design, places, HOVER_SPEED_HZ, hover_thrust);
    let cruise_settings = edgewise_settings(&design, &rotors, cruise_thrust, CRUISE_SPEED_HZ, true);
    let op = OperationSpec {
        rotors,
        flights: vec![
            FlightSpec {
                name: "hover".to_owned(),
                incidence_deg: 90.0,
                rotors: vec![],
            },
            FlightSpec {
                name: "cruise".to_owned(),
                incidence_deg: CRUISE_INCIDENCE_DEG,
                rotors: cruise_settings,
            },
        ],
        analysis: AnalysisSpec::default(),
    };
    Ok(v.finish(
        "Multicopter air taxi (EHang-class, invented): 8 lift rotors on 4 arms, pilot and passenger",
        op,
    ))
}
