//! Scenario types: serde descriptions of a vehicle (components, connections, bases, inputs and
//! outputs). Validation and assembly into a [`crate::dynamics::SecondOrderSystem`] live in
//! [`crate::dynamics::assembly`].

pub mod components;
