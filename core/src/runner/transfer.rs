//! The scenario's `[receiver]` and `[landing]` sections (`fixtures/ship-to-ship.toml`): read
//! through the rows of the core's [`Receiver`] and [`Landing`] (the ShipMotion FMU's
//! `receiver.*` and `landing.*`; module `section`), checked by line and key, and turned into
//! the core's [`Transfer`].

mod section;

use super::error::ScenarioError;
use crate::sea::{SeaState, ShipMotion, ShipResponse};
pub use crate::transfer::{Landing, Phase, Receiver, Transfer, TransferError};
pub use section::{Section, Source};

/// `[receiver]`'s key of the receiver's RAOs (the fields of `[rotator.sea.response]`; default:
/// the supply vessel of [`ShipResponse::supply_vessel`]).
const RESPONSE: &str = "response";

/// The receiver of a scenario's `[receiver]` section (its `response` subtable read apart).
fn receiver_of(receiver: &Section, src: Source<'_>) -> Result<Receiver, ScenarioError> {
    section::read(
        receiver,
        "receiver",
        &Receiver::rows::<Receiver>(),
        Receiver::default(),
        &Receiver::SCENARIO_REQUIRED,
        &[RESPONSE],
        src,
    )
}

/// The landing task of a scenario's `[landing]` section.
fn landing_of(landing: &Section, src: Source<'_>) -> Result<Landing, ScenarioError> {
    section::read(
        landing,
        "landing",
        &Landing::rows::<Landing>(),
        Landing::default(),
        &Landing::SCENARIO_REQUIRED,
        &[],
        src,
    )
}

/// Builds the transfer from the crane ship's motion (the rotator at its crane top), the sea it
/// sails in and the sections `[receiver]` and `[landing]`. `path` and `text` name the line of
/// a refused value.
pub fn transfer(
    crane: &ShipMotion,
    sea: &SeaState,
    receiver: &Section,
    landing: &Section,
    src: Source<'_>,
) -> Result<Transfer, ScenarioError> {
    let at = receiver_of(receiver, src)?;
    let task = landing_of(landing, src)?;
    let response = match receiver.get(RESPONSE) {
        None => ShipResponse::supply_vessel(),
        Some(r) => {
            let line = src.line_of(r.span().start);
            let refused = |e: String| src.invalid(format!("line {line}: [receiver.response] {e}"));
            let response: ShipResponse = r
                .get_ref()
                .clone()
                .try_into()
                .map_err(|e: toml::de::Error| refused(e.message().to_string()))?;
            response.validate().map_err(|e| refused(e.to_string()))?;
            response
        }
    };
    Transfer::new(crane.clone(), sea, &response, &at, task).map_err(|e| {
        src.invalid(match e {
            TransferError::Refused(e) => e.to_string(),
            TransferError::Sea(e) => format!("[receiver] {e}"),
        })
    })
}
