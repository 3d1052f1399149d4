//! Benchmark of the controller FMU's state over a long run (default 1.2 million
//! ticks: one hour at 333 Hz), through the exported C ABI in-process: serialised
//! state size, the median time of fmi3GetFMUState + fmi3SerializedFMUStateSize +
//! fmi3SerializeFMUState + fmi3FreeFMUState, and the resident memory (VmRSS) at the
//! start and end.
//!
//!     cargo run --release -p blind-grasp-controller-fmu --example state_hour -- [ticks] [law]
//!
//! `law`: 0 conventional_centroid (default), 1 conventional_gfo, 2 proposed.

use std::time::Instant;

use BlindGraspController::{M, vr};
use fmi_layer::abi::fmi3OK;

mod raw {
    fmu_testkit::raw_driver!(BlindGraspController);
}

fn rss_kib() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmRSS:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|v| v.parse().ok())
        })
        .unwrap_or(0)
}

fn main() {
    let mut args = std::env::args().skip(1);
    let ticks: usize = args
        .next()
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_200_000);
    let law: i64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(0);
    let sc = hand_object_plant::Scenario::by_name("paper-sim").expect("paper-sim");
    let mut pst = sc.initial.clone();
    let mut s = sc.model.sensors_buffer();
    sc.model.sense(&mut pst, &mut s);
    let p: Vec<f64> = s.p_fc_F.iter().flat_map(|v| v.iter().copied()).collect();
    let q0 = s.q.as_slice().to_vec();
    let ng = s.n_g_P.as_slice().to_vec();

    let r = raw::Raw::new(true);
    // debug logging off: the driver would keep every event message (its memory, not the FMU's)
    // SAFETY: a live instance; no categories.
    let off =
        unsafe { BlindGraspController::fmi3SetDebugLogging(r.inst, false, 0, std::ptr::null()) };
    assert_eq!(off, fmi3OK);
    assert_eq!(r.set_i64(vr::LAW, law), fmi3OK);
    assert_eq!(r.enter_init(0.0, 1e9), fmi3OK);
    assert_eq!(r.exit_init(), fmi3OK, "{:?}", r.messages());
    let ts = 0.003;
    let mut times = Vec::new();
    let mut sizes = Vec::new();
    let mut rss = Vec::new();
    let sample_every = (ticks / 200).max(1);
    let mut q = q0.clone();
    let t0 = Instant::now();
    for k in 0..ticks {
        if k > 0 {
            assert_eq!(r.enter_event(), fmi3OK);
        }
        assert_eq!(r.set_clock(vr::JOINTS_CLOCK, true), fmi3OK);
        if k.is_multiple_of(10) {
            assert_eq!(r.set_clock(vr::CONTACTS_CLOCK, true), fmi3OK);
            assert_eq!(r.set_f64(vr::P_FC, &p), fmi3OK);
            assert_eq!(r.set_bool(vr::CONTACT_VALID, &s.contact_valid), fmi3OK);
        }
        for (j, v) in q.iter_mut().enumerate() {
            *v = q0[j] + 1e-3 * ((k as f64) * 0.37 + j as f64).sin();
        }
        assert_eq!(r.set_f64(vr::Q, &q), fmi3OK);
        assert_eq!(r.set_f64(vr::N_G, &ng), fmi3OK);
        assert_eq!(r.f64s(vr::TAU, M).len(), M);
        assert_eq!(r.update(), fmi3OK);
        assert_eq!(r.enter_step(), fmi3OK);
        assert_eq!(r.do_step(k as f64 * ts, ts), fmi3OK);
        if k.is_multiple_of(sample_every) || k + 1 == ticks {
            let t = Instant::now();
            let st = r.get_state();
            let b = r.serialize(st);
            r.free_state(st);
            times.push(t.elapsed().as_secs_f64());
            sizes.push(b.len());
            rss.push(rss_kib());
        }
    }
    let wall = t0.elapsed().as_secs_f64();
    times.sort_by(f64::total_cmp);
    let med = times[times.len() / 2];
    let max = times[times.len() - 1];
    let (smin, smax) = (
        sizes.iter().copied().min().unwrap_or(0),
        sizes.iter().copied().max().unwrap_or(0),
    );
    // RSS after the first 1% of the run (allocator warm) vs the end
    let warm = rss[rss.len().min(3) - 1];
    let end = rss[rss.len() - 1];
    let peak = rss.iter().copied().max().unwrap_or(0);
    println!(
        "ticks                      {ticks} (law {law}, {:.1} s wall)",
        wall
    );
    println!("tick_count                 {}", r.u64(vr::TICK_COUNT));
    // the test driver keeps every log message it receives (its own memory, not the FMU's)
    println!("log messages kept by the driver {}", r.messages().len());
    println!(
        "serialized state [bytes]   min {smin} max {smax} ({} samples)",
        sizes.len()
    );
    println!(
        "get+serialize+free [us]    median {:.2} max {:.2}",
        med * 1e6,
        max * 1e6
    );
    println!(
        "VmRSS [KiB]                first {} after warm-up {warm} end {end} peak {peak} (end - warm-up {:+})",
        rss[0],
        end as i64 - warm as i64
    );
}
