//! Hand-object plant: dynamics, contact, sensors, integrators, scenarios.
