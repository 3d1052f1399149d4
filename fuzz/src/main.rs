//! `grasp-fuzz`: the fuzz harness ([`grasp_fuzz`]), every target or some.
//!
//!     cargo run --release -p grasp-fuzz                       # full run, ~1 million cases
//!     cargo run --release -p grasp-fuzz -- --scale 0.01       # 1 %
//!     cargo run --release -p grasp-fuzz -- --target can --cases 50000 --seed 7
//!
//! Prints one line per target (cases, seconds, result) and the total; exits 1 if
//! any case failed (the minimal failing input is printed), aborts on a hang.

use std::process::ExitCode;

fn main() -> ExitCode {
    let mut targets: Vec<String> = Vec::new();
    let mut cases: Option<u32> = None;
    let mut scale = 1.0f64;
    let mut seed = 1u64;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut val = |name: &str| {
            args.next().unwrap_or_else(|| {
                eprintln!("grasp-fuzz: {name} needs a value");
                std::process::exit(2)
            })
        };
        match a.as_str() {
            "--target" => targets.push(val("--target")),
            "--cases" => cases = val("--cases").parse().ok(),
            "--scale" => scale = val("--scale").parse().unwrap_or(f64::NAN),
            "--seed" => seed = val("--seed").parse().unwrap_or(1),
            "-h" | "--help" => {
                println!(
                    "grasp-fuzz [--target NAME]... [--cases N | --scale F] [--seed S]\n\
                     targets: {:?}; default cases per target: {:?}",
                    grasp_fuzz::TARGETS,
                    grasp_fuzz::TARGETS.map(grasp_fuzz::default_cases)
                );
                return ExitCode::SUCCESS;
            }
            other => {
                eprintln!("grasp-fuzz: unknown option {other} (see --help)");
                return ExitCode::from(2);
            }
        }
    }
    if !(scale.is_finite() && scale > 0.0) {
        eprintln!("grasp-fuzz: --scale must be > 0");
        return ExitCode::from(2);
    }
    if targets.is_empty() {
        targets = grasp_fuzz::TARGETS
            .iter()
            .map(|s| (*s).to_owned())
            .collect();
    }
    let mut total = 0u64;
    let mut failed = false;
    let t = std::time::Instant::now();
    for name in &targets {
        if !grasp_fuzz::TARGETS.contains(&name.as_str()) {
            eprintln!(
                "grasp-fuzz: unknown target {name} ({:?})",
                grasp_fuzz::TARGETS
            );
            return ExitCode::from(2);
        }
        let n = cases.unwrap_or_else(|| {
            ((f64::from(grasp_fuzz::default_cases(name)) * scale).ceil() as u32).max(1)
        });
        let r = grasp_fuzz::run_target(name, n, seed);
        total += u64::from(r.cases);
        match &r.failure {
            None => println!(
                "{:<10} {:>9} cases {:>8.1} s  ok",
                r.target, r.cases, r.seconds
            ),
            Some(f) => {
                failed = true;
                println!(
                    "{:<10} {:>9} cases {:>8.1} s  FAILED: {f}",
                    r.target, r.cases, r.seconds
                );
            }
        }
    }
    println!(
        "total      {total:>9} cases {:>8.1} s  {}",
        t.elapsed().as_secs_f64(),
        if failed {
            "FAILED"
        } else {
            "0 failures, 0 hangs"
        }
    );
    if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}
