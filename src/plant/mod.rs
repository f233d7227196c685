//! The plant: the two platforms ([`body`]), the cables' geometry and the structure matrix
//! ([`kinematics`]), and the inertial Newton-Euler dynamics ([`dynamics`]).

pub mod body;
pub mod dynamics;
pub mod kinematics;

pub use body::{Body, Geometry};
pub use dynamics::{
    BodyState, CableLoads, Plant, PlantState, RelativeState, StateVector, STATE_LEN,
};
