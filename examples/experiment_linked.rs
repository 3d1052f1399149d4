//! The experiments of Section IV-B linked directly as libraries (no FMI): the real-size
//! Allegro hand (scale 1) with Table II's gains on the thermos lid or the glasses case,
//! a rotation or translation task. The convergence study of the scale-1 plant
//! (plant/README.md) is run with it.
//!
//!     cargo run --release -p grasp-examples --example experiment_linked -- \
//!         <experiment-sphere|experiment-box|FILE.toml> <centroid|proposed> <rotate|translate|hold> \
//!         [enforced|bonded] [t_end_s]
//!
//! Environment, for studies: `EXP_SUBSTEPS` (RK4 substeps per period, compliant
//! contacts), `EXP_BONDED_SUBSTEPS`, `EXP_KN` / `EXP_KT` (contact stiffness [N/m]),
//! `EXP_DT` (tangential damping [N s/m]), `EXP_MU` (the true μ), `EXP_ARMATURE` (joint armature [kg m²]), `EXP_JOINT_DAMPING` ([N m s/rad]), `EXP_TRACE` (every
//! 100th tick on stderr).

use std::time::Instant;

use grasp_examples::experiment::{self, Task};
use hand_object_plant::scenario::IntegratorSection;
use hand_object_plant::{Scenario, ScenarioFile};

fn env_f64(name: &str) -> Result<Option<f64>, Box<dyn std::error::Error>> {
    Ok(match std::env::var(name) {
        Ok(v) => Some(v.parse()?),
        Err(_) => None,
    })
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let scen = args.next().unwrap_or_else(|| "experiment-box".into());
    let law = experiment::parse_law(&args.next().unwrap_or_else(|| "proposed".into()))?;
    let task = Task::parse(&args.next().unwrap_or_else(|| "rotate".into()))?;
    let enforced = match args.next().as_deref() {
        None | Some("enforced") | Some("true") => true,
        Some("bonded") | Some("false") => false,
        Some(o) => return Err(format!("contacts: enforced|bonded, not {o:?}").into()),
    };
    let t_end: f64 = args.next().map(|s| s.parse()).transpose()?.unwrap_or(10.0);

    let text = match ScenarioFile::embedded(&scen) {
        Some(t) => t.to_owned(),
        None => std::fs::read_to_string(&scen)?,
    };
    let mut file = ScenarioFile::parse(&text, &scen)?;
    file.contact.friction_enforced = enforced;
    if let Some(v) = env_f64("EXP_KN")? {
        file.contact.k_n_N_per_m = v;
    }
    if let Some(v) = env_f64("EXP_KT")? {
        file.contact.k_t_N_per_m = v;
    }
    if let Some(v) = env_f64("EXP_DT")? {
        file.contact.d_t_Ns_per_m = v;
    }
    if let Some(v) = env_f64("EXP_ARMATURE")? {
        file.hand.joint_armature_kgm2 = v;
    }
    if let Some(v) = env_f64("EXP_JOINT_DAMPING")? {
        file.hand.joint_damping_Nms_per_rad = v;
    }
    if let Some(v) = env_f64("EXP_MU")? {
        file.contact.mu = v;
    }
    if let IntegratorSection::Rk4 {
        substeps,
        bonded_substeps,
        ..
    } = &mut file.integrator
    {
        if let Some(v) = env_f64("EXP_SUBSTEPS")? {
            *substeps = Some(v as usize);
        }
        if let Some(v) = env_f64("EXP_BONDED_SUBSTEPS")? {
            *bonded_substeps = Some(v as usize);
        }
    }
    let sc = Scenario::build(file, &scen)?;
    let start = Instant::now();
    let r = experiment::run(
        &sc,
        law,
        task,
        t_end,
        std::env::var_os("EXP_TRACE").is_some(),
    )?;
    let wall = start.elapsed().as_secs_f64();
    println!("{wall:.3} s wall  {r}");
    Ok(())
}
