//! HandObjectPlant FMU: adapter over the hand-object plant.
