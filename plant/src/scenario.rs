//! Scenarios.
pub struct Scenario;
pub struct ScenarioFile;
