//! The jobs' replay pages: one page per run of the paper job and of the experiments
//! job, with the run's law, ε, μ and contact model on the page
//! (`grasp_replay::write_job_page`).

use std::path::{Path, PathBuf};

use grasp_law::{LawKind, fmu_value};
use grasp_master::Recording;
use grasp_master::Result;
use grasp_replay::{ReplayOptions, apply_controller_settings, write_job_page};

use crate::experiments::{ExperimentRun, table_ii_overrides};
use crate::pair::RunSpec;

/// The paper job's page of one run: `<out_dir>/replay/<csv name>.html`, with the
/// run's law, ε, μ and contact model on the page.
pub fn write_paper_page(
    out_dir: &Path,
    csv_name: &str,
    spec: &RunSpec,
    mu: f64,
    rec: &Recording,
) -> Result<PathBuf> {
    let mut o = ReplayOptions {
        scenario: spec.scenario.clone().unwrap_or_else(|| "paper-sim".into()),
        law: spec.law,
        mu: Some(mu),
        ..ReplayOptions::default()
    };
    apply_controller_settings(&mut o, &spec.controller_overrides);
    let law = spec.law.unwrap_or(LawKind::Proposed);
    o.subtitle = vec![
        format!("law {} {}", fmu_value(law), grasp_law::name(law)),
        match (law, o.epsilon) {
            (LawKind::Proposed, Some(e)) => format!("\u{3b5} = {e} N (margin study)"),
            (LawKind::Proposed, None) => "\u{3b5} = 0.3 N (Table I)".to_owned(),
            _ => "\u{3b5} = 0".to_owned(),
        },
        match spec.friction_enforced {
            Some(true) => "friction enforced (compliant contacts, real slip)".to_owned(),
            _ => "bonded contacts (the paper's method)".to_owned(),
        },
    ];
    write_job_page(out_dir, csv_name, o, rec)
}

/// The experiments job's page of one run (Section IV-B at scale 1):
/// `<out_dir>/replay/<csv name>.html`, with the object, law, task, Table II's
/// ε and μ̂ and the true μ on the page.
pub fn write_experiment_page(
    out_dir: &Path,
    csv_name: &str,
    run: &ExperimentRun,
) -> Result<PathBuf> {
    let mut o = ReplayOptions {
        scenario: run.object.clone(),
        law: Some(run.law),
        mu: Some(run.mu),
        ..ReplayOptions::default()
    };
    apply_controller_settings(&mut o, &table_ii_overrides());
    if run.law != LawKind::Proposed {
        // (11)+(13) plan no forces; the gfo law is (20) with ε = 0.
        o.epsilon = None;
    }
    o.subtitle = vec![
        format!("law {} {}", fmu_value(run.law), grasp_law::name(run.law)),
        format!(
            "{} task, {} (Section IV-B, Table II gains, scale 1)",
            run.task.name(),
            run.object
        ),
        match (run.law, o.epsilon) {
            (LawKind::Proposed, Some(e)) => {
                format!("\u{3b5} = {e} N, \u{3bc}\u{302} = {} (Table II)", o.mu_hat)
            }
            (LawKind::ConventionalGfo, _) => {
                format!("\u{3b5} = 0, \u{3bc}\u{302} = {} (Table II)", o.mu_hat)
            }
            _ => "no planned forces (centroid law)".to_owned(),
        },
        format!(
            "true \u{3bc} = {}{}; friction enforced (compliant contacts, real slip)",
            run.mu,
            if run.mu_study { " (\u{3bc} range)" } else { "" }
        ),
    ];
    write_job_page(out_dir, csv_name, o, &run.recording)
}
