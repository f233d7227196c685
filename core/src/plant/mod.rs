//! The plant: the two platforms ([`body`]), the cables' geometry and the structure matrix
//! ([`kinematics`]), the inertial Newton-Euler dynamics ([`dynamics`]), and the elastic
//! cables and winch drives above the paper's ideal ones ([`winch`]), and the load's contact
//! with the receiving deck ([`contact`]).

pub mod body;
pub mod contact;
pub mod dynamics;
pub mod kinematics;
pub mod winch;

pub use body::{Body, Geometry};
pub use dynamics::{
    BodyState, CableLoads, Plant, PlantState, RelativeState, StateVector, STATE_LEN, VELOCITIES,
};
