//! The native runner behind `cablesim`: scenario files ([`scenario`]), the `csv` rotator
//! motion ([`motion_table`]), the trajectory CSV columns ([`trajectory`]), what a run asks of
//! the cables ([`reach`]) and along a task ([`reach_task`]) and the ship-to-ship set point ([`transfer`]).

pub mod error;
pub mod motion_table;
pub mod reach;
pub mod reach_task;
pub mod scenario;
pub mod summary;
pub mod trajectory;
pub mod transfer;
