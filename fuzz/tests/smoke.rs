//! The short version of the fuzz harness for CI (about 1 % of the full run's
//! cases per target); the full run is `cargo run --release -p grasp-fuzz`.

#[test]
fn every_target_survives_a_smoke_run() {
    for t in grasp_fuzz::TARGETS {
        let n = (grasp_fuzz::default_cases(t) / 200).max(50);
        let r = grasp_fuzz::run_target(t, n, 11);
        assert!(r.failure.is_none(), "{t}: {:?}", r.failure);
        assert_eq!(r.cases, n);
    }
}
