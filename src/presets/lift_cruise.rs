//! A four-seat lift+cruise air taxi (Wisk/Archer-class): a fuselage, a high wing, two
//! longitudinal booms under the wing with four lift rotors each (group "lift", stopped in
//! cruise) and a pusher propeller at the tail (group "cruise", stopped in hover); a battery under
//! the wing; a pilot and three passengers. Invented but plausible numbers; each is documented with
//! its reason in `docs/vehicles.md` ("Lift+cruise").
//!
//! Structure (all beams unreduced): `fuselage` (box beam along x), `wing_left` / `wing_right`
//! (wing boxes from the fuselage centre line, rigidly attached above the `wing` station),
//! `boom_left` / `boom_right` (tubes along x, their `mid` node rigidly attached under the wing's
//! `boom` node), `battery` (lumped). Rotors: `RotorSpec` masses at the boom nodes and the
//! fuselage `tail`.

use super::PresetError;
use super::parts::{
    BoxSection, Fuselage, G_M_S2, RotorDesign, RotorPlace, TAIL_CONE, Tube, Vehicle, airframe_beam,
    alternating_spin, edgewise_settings, rotor, rotors_at, sig4, wing_half,
};
use crate::model::ComponentSpec;
use crate::model::VehicleSpec;
use crate::model::operation::{AnalysisSpec, FlightSpec, OperationSpec, RotorSetting, Spin};

/// File name of the preset.
pub const FILE: &str = "lift-cruise.json";
/// Fuselage axis height, m.
pub const FUSELAGE_Z_M: f64 = 1.0;
/// Wing station along x (quarter chord), m.
pub const WING_X_M: f64 = -0.6;
/// Wing height, m.
pub const WING_Z_M: f64 = 2.0;
/// Wing half-span, m.
pub const WING_HALF_SPAN_M: f64 = 6.0;
/// Lateral position of the booms, m.
pub const BOOM_Y_M: f64 = 2.4;
/// Boom height (under the wing), m.
pub const BOOM_Z_M: f64 = 1.85;
/// Lift-rotor stations along the boom relative to the wing: (node, Δx m).
pub const BOOM_ROTORS: [(&str, f64); 4] = [
    ("front_tip", 3.8),
    ("front", 1.5),
    ("rear", -1.5),
    ("rear_tip", -3.8),
];
/// Lift-rotor speed, Hz (tip speed 2π · 18.8 · 1.1 = 130 m/s).
pub const LIFT_SPEED_HZ: f64 = 18.8;
/// Pusher speed, Hz (tip speed 2π · 22 · 1.0 = 138 m/s).
pub const PUSHER_SPEED_HZ: f64 = 22.0;
/// Lift-to-drag ratio in cruise (pusher thrust = weight / (L/D)).
pub const CRUISE_LIFT_TO_DRAG: f64 = 10.0;
/// Share of the weight the lift rotors carry in the transition (the wing carries the rest).
pub const TRANSITION_LIFT_SHARE: f64 = 0.6;

/// The lift rotor: 2 blades, 2.2 m diameter; motor and controller 16 kg, hub and blades 6 kg
/// (blades 5 kg).
pub fn lift_rotor() -> RotorDesign {
    RotorDesign {
        blades: 2,
        radius_m: 1.1,
        mass_kg: 22.0,
        blade_mass_kg: 5.0,
        one_p_hover: 0.02,
        one_p_edgewise: 0.04,
        blade_passage: 0.01,
    }
}

/// The pusher: 3 blades, 2.0 m diameter; motor, controller, hub and blades 35 kg (blades 4.5 kg);
/// it works in the fuselage wake, so its axial-flow 1P and blade-passage fractions are larger.
pub fn pusher() -> RotorDesign {
    RotorDesign {
        blades: 3,
        radius_m: 1.0,
        mass_kg: 35.0,
        blade_mass_kg: 4.5,
        one_p_hover: 0.03,
        one_p_edgewise: 0.03,
        blade_passage: 0.02,
    }
}

/// The fuselage: cabin box 1.4 m wide, 1.5 m high, 3 mm wall, 35 kg/m non-structural (skin,
/// floor, interior, systems); tail cone 0.8 × 0.9 m, 2.5 mm, 12 kg/m. Avionics 20 kg at the nose,
/// landing gear 60 kg below the wing station, tail surfaces 30 kg at the tail.
fn fuselage() -> ComponentSpec {
    Fuselage {
        z_m: FUSELAGE_Z_M,
        stations_x_m: [3.0, 1.8, 0.6, WING_X_M, -2.2, -5.0],
        cabin: BoxSection {
            width_m: 1.4,
            height_m: 1.5,
            wall_m: 0.003,
            nonstructural_kg_m: 35.0,
        },
        cone: TAIL_CONE,
        tail_item: ("tail_surfaces", 30.0, [0.0, 0.0, 0.5], [1.0, 3.0, 1.0]),
    }
    .component()
}

/// A wing half from the centre line (y = 0) to the tip: box 0.8 m (chordwise) × 0.22 m, 4 mm wall,
/// 8 kg/m of skins, ribs, flaps and wiring.
fn wing(sy: f64) -> ComponentSpec {
    let section = BoxSection {
        width_m: 0.8,
        height_m: 0.22,
        wall_m: 0.004,
        nonstructural_kg_m: 8.0,
    };
    wing_half(
        WING_X_M,
        WING_Z_M,
        sy,
        ("boom", BOOM_Y_M),
        WING_HALF_SPAN_M,
        section,
    )
}

/// A boom: 220 mm tube, 3 mm wall, 3 kg/m of fairing and wiring, from the front tip rotor to the
/// rear tip rotor, `mid` under the wing.
fn boom(sy: f64) -> ComponentSpec {
    let at = |dx: f64| [WING_X_M + dx, sy * BOOM_Y_M, BOOM_Z_M];
    let sec = Tube {
        diameter_m: 0.22,
        wall_m: 0.003,
        nonstructural_kg_m: 3.0,
    }
    .section();
    let [a, b, c, d] = BOOM_ROTORS;
    airframe_beam(
        &[
            (a.0, at(a.1)),
            (b.0, at(b.1)),
            ("mid", at(0.0)),
            (c.0, at(c.1)),
            (d.0, at(d.1)),
        ],
        vec![sec; 4],
        2,
        &[],
    )
}

/// The lift+cruise preset.
pub fn vehicle() -> Result<VehicleSpec, PresetError> {
    let mut v = Vehicle::default();
    v.add("fuselage", fuselage());
    for (side, sy) in [("left", 1.0), ("right", -1.0)] {
        let w = format!("wing_{side}");
        let b = format!("boom_{side}");
        v.add(&w, wing(sy));
        v.add(&b, boom(sy));
        v.attach("fuselage/wing", &format!("{w}/root"));
        v.attach(&format!("{w}/boom"), &format!("{b}/mid"));
    }
    // 450 kg pack, 1.6 × 1.2 × 0.25 m, under the cabin floor at the wing station
    v.battery(
        "fuselage/wing",
        [WING_X_M, 0.0, 0.25],
        450.0,
        [1.6, 1.2, 0.25],
    );
    v.seat("pilot", "fuselage/cockpit", [1.8, 0.35, 0.35]);
    v.seat("passenger_front", "fuselage/cockpit", [1.8, -0.35, 0.35]);
    v.seat("passenger_rear_left", "fuselage/cabin", [0.6, 0.35, 0.35]);
    v.seat("passenger_rear_right", "fuselage/cabin", [0.6, -0.35, 0.35]);

    let lift = lift_rotor();
    let push = pusher();
    let mut places = Vec::new();
    for (s, side) in ["left", "right"].iter().enumerate() {
        for (k, (node, _)) in BOOM_ROTORS.iter().enumerate() {
            // alternate along each boom, mirrored across the vehicle
            places.push(RotorPlace {
                name: format!("lift_{side}_{node}"),
                node: format!("boom_{side}/{node}"),
                group: "lift".to_owned(),
                spin: alternating_spin(s, k),
            });
        }
    }
    let n_lift = places.len() as f64;
    let mass = v.mass_kg() + n_lift * lift.mass_kg + push.mass_kg;
    let weight = mass * G_M_S2;
    let hover_thrust = sig4(weight / n_lift);
    let transition_thrust = sig4(TRANSITION_LIFT_SHARE * weight / n_lift);
    let cruise_push = sig4(weight / CRUISE_LIFT_TO_DRAG);
    let mut rotors = rotors_at(&lift, places, LIFT_SPEED_HZ, hover_thrust);
    let pusher_rotor = rotor(
        &push,
        RotorPlace {
            name: "pusher".to_owned(),
            node: "fuselage/tail".to_owned(),
            group: "cruise".to_owned(),
            spin: Spin::Ccw,
        },
        rotors.len(),
        PUSHER_SPEED_HZ,
        cruise_push,
        false,
        0,
    );
    rotors.push(pusher_rotor);
    let lift_rotors = rotors.iter().filter(|r| r.group == "lift");
    let mut transition =
        edgewise_settings(&lift, lift_rotors, transition_thrust, LIFT_SPEED_HZ, false);
    let pusher_at_zero = RotorSetting {
        select: "cruise".to_owned(),
        incidence_deg: Some(0.0),
        ..RotorSetting::default()
    };
    transition.push(pusher_at_zero.clone());
    let stopped = |group: &str| RotorSetting {
        select: group.to_owned(),
        turning: Some(false),
        ..RotorSetting::default()
    };
    let op = OperationSpec {
        rotors,
        flights: vec![
            FlightSpec {
                name: "hover".to_owned(),
                incidence_deg: 90.0,
                rotors: vec![pusher_at_zero.clone(), stopped("cruise")],
            },
            FlightSpec {
                name: "transition".to_owned(),
                incidence_deg: 90.0,
                rotors: transition,
            },
            FlightSpec {
                name: "cruise".to_owned(),
                incidence_deg: 90.0,
                rotors: vec![stopped("lift"), pusher_at_zero],
            },
        ],
        analysis: AnalysisSpec::default(),
    };
    Ok(v.finish(
        "Lift+cruise air taxi (Wisk/Archer-class, invented): 8 lift rotors on 2 booms, pusher, pilot and 3 passengers",
        op,
    ))
}
