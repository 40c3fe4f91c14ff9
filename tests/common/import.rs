//! The import fixtures (NASTRAN-95 runs of `tests/fixtures/nastran/run.py`, universal files of
//! `tests/fixtures/uff/gen.py`) and the import request of the tests that read them.

use uam_comfort::import::component::{NodeRequest, Request};

/// Print file of the free-free stick airframe.
pub const STICK_F06: &str = include_str!("../fixtures/nastran/stick.f06");
/// Punch file of the stick.
pub const STICK_PCH: &str = include_str!("../fixtures/nastran/stick.pch");
/// Bulk-data deck of the stick.
pub const STICK_DAT: &str = include_str!("../fixtures/nastran/stick.dat");
/// Print file of the cantilever.
pub const CANT_F06: &str = include_str!("../fixtures/nastran/cantilever.f06");
/// Punch file of the cantilever.
pub const CANT_PCH: &str = include_str!("../fixtures/nastran/cantilever.pch");
/// Universal file (records 15 and 55) of the stick.
pub const STICK_UNV: &str = include_str!("../fixtures/uff/stick.unv");
/// Universal file with records 58 (functions).
pub const REC58: &str = include_str!("../fixtures/uff/record58.unv");

/// An import request for component `airframe` naming the grids `nodes` (name, grid id); mass
/// from the modes.
pub fn request(nodes: &[(&str, u64)]) -> Request {
    Request {
        name: "airframe".into(),
        nodes: nodes
            .iter()
            .map(|(n, g)| NodeRequest {
                name: (*n).into(),
                id: *g,
            })
            .collect(),
        mass: None,
    }
}

/// The stick airframe's named grids: nose 1, wing root 10, tips 12 and 22, tail 5.
pub fn stick_request() -> Request {
    request(&[
        ("nose", 1),
        ("wing_root", 10),
        ("tip_left", 12),
        ("tip_right", 22),
        ("tail", 5),
    ])
}
