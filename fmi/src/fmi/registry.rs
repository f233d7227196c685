//! Every model this library serves, above the models: `fmi2Instantiate` picks one by GUID,
//! `fmu-package` writes one .fmu per entry. Adding a model is one line in [`registry`].

use super::model::{InstanceContext, Model, ModelError, ModelInfo};
use std::sync::Arc;

/// One entry of the registry: a model's description and its constructor.
#[derive(Clone, Copy)]
pub struct ModelEntry {
    /// The model's description.
    pub info: fn() -> Arc<ModelInfo>,
    /// Creates an instance.
    pub create: fn(&InstanceContext) -> Result<Box<dyn Model>, ModelError>,
}

impl ModelEntry {
    /// The entry of model type `M`.
    pub fn of<M: Model + 'static>() -> Self {
        Self {
            info: M::info,
            create: |ctx| Ok(Box::new(M::instantiate(ctx)?)),
        }
    }
}

impl std::fmt::Debug for ModelEntry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ModelEntry")
            .field("model_identifier", &(self.info)().model_identifier)
            .finish()
    }
}

/// Every model this library serves. `fmi2Instantiate` searches it by GUID; `fmu-package`
/// writes one .fmu per entry.
pub fn registry() -> Vec<ModelEntry> {
    vec![
        ModelEntry::of::<super::robot::CableRobot>(),
        ModelEntry::of::<super::ship::ShipMotionFmu>(),
        ModelEntry::of::<super::vessel::VesselFmu>(),
    ]
}

/// Where the model description of `model_identifier` is committed, from the repository root:
/// `modelDescription/modelDescription.xml` for the robot (the path hosts and docs have always
/// used), `modelDescription/<model_identifier>.xml` for the companion FMUs.
pub fn committed_path(model_identifier: &str) -> String {
    if model_identifier == super::robot::MODEL_IDENTIFIER {
        "modelDescription/modelDescription.xml".into()
    } else {
        format!("modelDescription/{model_identifier}.xml")
    }
}

/// The registered model with this GUID.
pub fn find_by_guid(guid: &str) -> Option<ModelEntry> {
    registry().into_iter().find(|e| (e.info)().guid == guid)
}

/// The registered model with this identifier.
pub fn find_by_identifier(id: &str) -> Option<ModelEntry> {
    registry()
        .into_iter()
        .find(|e| (e.info)().model_identifier == id)
}
