//! A five-seat tilt-rotor air taxi (Joby-class): a fuselage, a high wing with two tilting rotors
//! per side (inboard and tip), a tailplane with a tilting rotor at each tip (six rotors), a battery
//! under the wing, a pilot and four passengers. Incidence 90° in hover, 45° in the transition, 3°
//! in cruise (slowed rotors). Invented but plausible numbers; each is documented with its reason
//! in `docs/vehicles.md` ("Tilt-rotor").
//!
//! Structure (all beams unreduced): `fuselage` (box beam along x), `wing_left` / `wing_right` (wing
//! boxes from the centre line, rigidly attached above the `wing` station), `tailplane` (one box
//! beam tip to tip, its `centre` rigidly attached to the fuselage `tail`), `battery` (lumped).
//! Rotors: `RotorSpec` masses (rotor, motor, nacelle, tilt actuator) at the wing and tailplane
//! nodes.

use super::PresetError;
use super::parts::{
    BoxSection, Fuselage, G_M_S2, RotorDesign, RotorPlace, TAIL_CONE, Vehicle, airframe_beam,
    edgewise_settings, rotors_at, sig4, wing_half,
};
use crate::model::ComponentSpec;
use crate::model::VehicleSpec;
use crate::model::operation::{AnalysisSpec, FlightSpec, OperationSpec, Spin};

/// File name of the preset.
pub const FILE: &str = "tiltrotor.json";
/// Fuselage axis height, m.
pub const FUSELAGE_Z_M: f64 = 1.0;
/// Wing station along x, m.
pub const WING_X_M: f64 = -0.1;
/// Wing height, m.
pub const WING_Z_M: f64 = 2.0;
/// Inboard rotor station, m from the centre line.
pub const INBOARD_Y_M: f64 = 2.3;
/// Wing half-span (tip rotor station), m.
pub const WING_HALF_SPAN_M: f64 = 5.6;
/// Tailplane station along x, m.
pub const TAIL_X_M: f64 = -4.6;
/// Tailplane height, m.
pub const TAIL_Z_M: f64 = 2.2;
/// Tailplane half-span (tail rotor station), m.
pub const TAIL_HALF_SPAN_M: f64 = 2.0;
/// Rotor speed in hover and transition, Hz (tip speed 2π · 14.3 · 1.45 = 130 m/s).
pub const HOVER_SPEED_HZ: f64 = 14.3;
/// Rotor speed in cruise, Hz (slowed to 100 m/s tip speed).
pub const CRUISE_SPEED_HZ: f64 = 11.0;
/// Transition incidence, degrees.
pub const TRANSITION_INCIDENCE_DEG: f64 = 45.0;
/// Cruise incidence, degrees.
pub const CRUISE_INCIDENCE_DEG: f64 = 3.0;
/// Lift-to-drag ratio in cruise (total thrust = weight / (L/D)).
pub const CRUISE_LIFT_TO_DRAG: f64 = 12.0;
/// Share of the weight the rotors carry in the transition (the wing carries the rest).
pub const TRANSITION_LIFT_SHARE: f64 = 0.7;

/// The tilting proprotor: 5 blades, 2.9 m diameter; rotor, motor, nacelle and tilt actuator
/// 55 kg at the hub node (blades 12 kg).
pub fn rotor_design() -> RotorDesign {
    RotorDesign {
        blades: 5,
        radius_m: 1.45,
        mass_kg: 55.0,
        blade_mass_kg: 12.0,
        one_p_hover: 0.02,
        one_p_edgewise: 0.05,
        blade_passage: 0.01,
    }
}

/// The fuselage: cabin box 1.5 m wide, 1.5 m high, 3 mm wall, 35 kg/m non-structural; tail cone
/// 0.8 × 0.9 m, 2.5 mm, 12 kg/m. Avionics 20 kg at the nose, landing gear 60 kg below the wing
/// station, fin 20 kg at the tail.
fn fuselage() -> ComponentSpec {
    Fuselage {
        z_m: FUSELAGE_Z_M,
        stations_x_m: [3.2, 2.2, 1.0, WING_X_M, -1.6, TAIL_X_M],
        cabin: BoxSection {
            width_m: 1.5,
            height_m: 1.5,
            wall_m: 0.003,
            nonstructural_kg_m: 35.0,
        },
        cone: TAIL_CONE,
        tail_item: ("fin", 20.0, [0.0, 0.0, 0.6], [1.0, 0.1, 1.2]),
    }
    .component()
}

/// A wing half from the centre line to the tip: box 0.75 m (chordwise) × 0.24 m, 5 mm wall
/// (stiffer than a lift+cruise wing: it carries the tilting nacelles), 10 kg/m non-structural.
fn wing(sy: f64) -> ComponentSpec {
    let section = BoxSection {
        width_m: 0.75,
        height_m: 0.24,
        wall_m: 0.005,
        nonstructural_kg_m: 10.0,
    };
    wing_half(
        WING_X_M,
        WING_Z_M,
        sy,
        ("inboard", INBOARD_Y_M),
        WING_HALF_SPAN_M,
        section,
    )
}

/// The tailplane, tip to tip: box 0.5 m × 0.12 m, 3 mm wall, 4 kg/m non-structural.
fn tailplane() -> ComponentSpec {
    let at = |y: f64| [TAIL_X_M, y, TAIL_Z_M];
    let sec = BoxSection {
        width_m: 0.5,
        height_m: 0.12,
        wall_m: 0.003,
        nonstructural_kg_m: 4.0,
    }
    .section();
    airframe_beam(
        &[
            ("tip_left", at(TAIL_HALF_SPAN_M)),
            ("centre", at(0.0)),
            ("tip_right", at(-TAIL_HALF_SPAN_M)),
        ],
        vec![sec.clone(), sec],
        2,
        &[],
    )
}

/// The tilt-rotor preset.
pub fn vehicle() -> Result<VehicleSpec, PresetError> {
    let mut v = Vehicle::default();
    v.add("fuselage", fuselage());
    for (side, sy) in [("left", 1.0), ("right", -1.0)] {
        let w = format!("wing_{side}");
        v.add(&w, wing(sy));
        v.attach("fuselage/wing", &format!("{w}/root"));
    }
    v.add("tailplane", tailplane());
    v.attach("fuselage/tail", "tailplane/centre");
    // 500 kg pack, 1.8 × 1.2 × 0.25 m, under the cabin floor at the wing station
    v.battery(
        "fuselage/wing",
        [WING_X_M, 0.0, 0.25],
        500.0,
        [1.8, 1.2, 0.25],
    );
    v.seat("pilot", "fuselage/cockpit", [2.2, 0.0, 0.35]);
    v.seat("passenger_1_left", "fuselage/cabin", [1.0, 0.35, 0.35]);
    v.seat("passenger_1_right", "fuselage/cabin", [1.0, -0.35, 0.35]);
    v.seat("passenger_2_left", "fuselage/wing", [WING_X_M, 0.35, 0.35]);
    v.seat(
        "passenger_2_right",
        "fuselage/wing",
        [WING_X_M, -0.35, 0.35],
    );

    let design = rotor_design();
    let slots: [(&str, &str, &str, Spin); 6] = [
        ("wing_left_tip", "wing_left/tip", "wing", Spin::Ccw),
        ("wing_left_inboard", "wing_left/inboard", "wing", Spin::Cw),
        (
            "wing_right_inboard",
            "wing_right/inboard",
            "wing",
            Spin::Ccw,
        ),
        ("wing_right_tip", "wing_right/tip", "wing", Spin::Cw),
        ("tail_left", "tailplane/tip_left", "tail", Spin::Ccw),
        ("tail_right", "tailplane/tip_right", "tail", Spin::Cw),
    ];
    let n = slots.len() as f64;
    let weight = (v.mass_kg() + n * design.mass_kg) * G_M_S2;
    let hover_thrust = sig4(weight / n);
    let transition_thrust = sig4(TRANSITION_LIFT_SHARE * weight / n);
    let cruise_thrust = sig4(weight / CRUISE_LIFT_TO_DRAG / n);
    let places = slots
        .iter()
        .map(|(name, node, group, spin)| RotorPlace {
            name: (*name).to_owned(),
            node: (*node).to_owned(),
            group: (*group).to_owned(),
            spin: *spin,
        })
        .collect();
    let rotors = rotors_at(&design, places, HOVER_SPEED_HZ, hover_thrust);
    let settings =
        |thrust: f64, speed_hz: f64| edgewise_settings(&design, &rotors, thrust, speed_hz, true);
    let op = OperationSpec {
        flights: vec![
            FlightSpec {
                name: "hover".to_owned(),
                incidence_deg: 90.0,
                rotors: vec![],
            },
            FlightSpec {
                name: "transition".to_owned(),
                incidence_deg: TRANSITION_INCIDENCE_DEG,
                rotors: settings(transition_thrust, HOVER_SPEED_HZ),
            },
            FlightSpec {
                name: "cruise".to_owned(),
                incidence_deg: CRUISE_INCIDENCE_DEG,
                rotors: settings(cruise_thrust, CRUISE_SPEED_HZ),
            },
        ],
        rotors,
        analysis: AnalysisSpec::default(),
    };
    Ok(v.finish(
        "Tilt-rotor air taxi (Joby-class, invented): 6 tilting rotors on wing and tailplane, pilot and 4 passengers",
        op,
    ))
}
