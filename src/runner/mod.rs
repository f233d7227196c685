//! The native runner behind `cablesim`: scenario files ([`scenario`]), the `csv` rotator
//! motion ([`motion_table`]) and the trajectory CSV columns ([`trajectory`]).

pub mod error;
pub mod motion_table;
pub mod scenario;
pub mod summary;
pub mod trajectory;
