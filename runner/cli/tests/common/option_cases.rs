// The option walk's table (issue 24, item 3): one case per option of every
// subcommand of `grasp-runner` (the `replay` options from
// `grasp_replay::OPTIONS`). Included by the binary's unit test, which
// checks through clap's introspection that every option has a case (a new option
// without one fails), and by `tests/option_walk.rs`, which runs every case.
//
// In `argv` and the expected text: `{D}` is the test's scratch directory (also the
// working directory; it holds `fifo` (a FIFO), `rec.csv` (a short recording of
// `run`) and `cfg.toml`), `{C}` / `{P}` the controller / plant FMU, `{FMU_DIR}`
// their directory.

/// What a case must show.
#[allow(dead_code)]
pub enum Expect {
    /// Exit 0 and the file (relative to `{D}`; `-` = stdout) contains the text.
    Effect(&'static str, &'static str),
    /// Exit 0 and the last row of the CSV file has a time below the bound.
    LastTimeBelow(&'static str, f64),
    /// A non-zero exit and the text on stderr (the option or the reason named).
    Refused(&'static str),
}

/// (subcommand, option, argv after the binary, expectation).
pub type Case = (&'static str, &'static str, &'static [&'static str], Expect);

const fn case(
    sub: &'static str,
    opt: &'static str,
    argv: &'static [&'static str],
    e: Expect,
) -> Case {
    (sub, opt, argv, e)
}

use Expect::{Effect, LastTimeBelow, Refused};

macro_rules! paper {
    ($($a:literal),*) => {
        &["paper", "--fmu-dir", "{FMU_DIR}", "--t-end", "0.02", "--laws", "2", "--friction",
          "off", "--margin-study", "none", "--out", "{D}/p" $(, $a)*]
    };
}
macro_rules! run {
    ($($a:literal),*) => {
        &["run", "--controller", "{C}", "--plant", "{P}", "--t-end", "0.02", "--out",
          "{D}/r.csv" $(, $a)*]
    };
}

#[rustfmt::skip]
pub const CASES: &[Case] = &[
    // paper
    case(
        "paper",
        "--fmu-dir",
        &[
            "paper",
            "--fmu-dir",
            "{D}/nofmus",
            "--t-end",
            "0.02",
            "--laws",
            "2",
            "--friction",
            "off",
            "--margin-study",
            "none",
            "--out",
            "{D}/p0",
        ],
        Refused("{D}/nofmus"),
    ),
    case("paper", "--out", paper!(), Effect("p/summary.txt", "")),
    case(
        "paper",
        "--t-end",
        paper!(),
        LastTimeBelow("p/law2-proposed-no-slip.csv", 0.021),
    ),
    case(
        "paper",
        "--mu",
        paper!("--mu", "0.55"),
        Effect("p/summary.txt", "0.55"),
    ),
    case(
        "paper",
        "--scenario",
        paper!("--scenario", "{D}/fifo"),
        Refused("not a regular file"),
    ),
    case(
        "paper",
        "--laws",
        paper!(),
        Effect("p/law2-proposed-no-slip.csv", "time,tick"),
    ),
    case(
        "paper",
        "--friction",
        &[
            "paper",
            "--fmu-dir",
            "{FMU_DIR}",
            "--t-end",
            "0.02",
            "--laws",
            "2",
            "--friction",
            "on",
            "--margin-study",
            "none",
            "--out",
            "{D}/pf",
        ],
        Effect("pf/law2-proposed-friction-enforced.csv", "time,tick"),
    ),
    case(
        "paper",
        "--margin-study",
        &[
            "paper",
            "--fmu-dir",
            "{FMU_DIR}",
            "--t-end",
            "0.02",
            "--laws",
            "2",
            "--friction",
            "off",
            "--margin-study",
            "0.7",
            "--out",
            "{D}/pm",
        ],
        Effect("pm/law2-proposed-eps0.7-no-slip.csv", "time,tick"),
    ),
    case(
        "paper",
        "--set",
        paper!("--set", "no_such_parameter=1"),
        Refused("no_such_parameter"),
    ),
    case(
        "paper",
        "--plant-set",
        paper!("--plant-set", "no_such_parameter=1"),
        Refused("no_such_parameter"),
    ),
    // run
    case(
        "run",
        "--config",
        &[
            "run",
            "--controller",
            "{C}",
            "--plant",
            "{P}",
            "--config",
            "{D}/cfg.toml",
        ],
        LastTimeBelow("cfg.csv", 0.021),
    ),
    case(
        "run",
        "--fmu-dir",
        &[
            "run",
            "--fmu-dir",
            "{FMU_DIR}",
            "--t-end",
            "0.02",
            "--out",
            "{D}/fd.csv",
        ],
        Effect("fd.csv", "time,tick"),
    ),
    case(
        "run",
        "--controller",
        &[
            "run",
            "--controller",
            "{D}/nofile.fmu",
            "--plant",
            "{P}",
            "--out",
            "none",
        ],
        Refused("nofile.fmu"),
    ),
    case(
        "run",
        "--plant",
        &[
            "run",
            "--controller",
            "{C}",
            "--plant",
            "{D}/nofile.fmu",
            "--out",
            "none",
        ],
        Refused("nofile.fmu"),
    ),
    case("run", "--law", run!("--law", "7"), Refused("law")),
    case(
        "run",
        "--scenario",
        run!("--scenario", "{D}/fifo"),
        Refused("not a regular file"),
    ),
    case(
        "run",
        "--friction-enforced",
        run!("--friction-enforced", "maybe"),
        Refused("friction_enforced"),
    ),
    case("run", "--t-end", run!(), LastTimeBelow("r.csv", 0.021)),
    case("run", "--out", run!(), Effect("r.csv", "time,tick")),
    case(
        "run",
        "--mu",
        run!("--mu", "0.55"),
        Effect("-", "(mu 0.55)"),
    ),
    case(
        "run",
        "--set",
        run!("--set", "no_such_parameter=1"),
        Refused("no_such_parameter"),
    ),
    case(
        "run",
        "--plant-set",
        run!("--plant-set", "no_such_parameter=1"),
        Refused("no_such_parameter"),
    ),
    case(
        "run",
        "--save-state",
        run!("--save-state", "{D}/st"),
        Refused("--at"),
    ),
    case("run", "--at", run!("--at", "0.01"), Refused("--save-state")),
    case(
        "run",
        "--coupling",
        run!("--coupling", "wire"),
        Refused("coupling"),
    ),
    case(
        "run",
        "--joint-map",
        run!("--coupling", "bus", "--joint-map", "{D}/fifo"),
        Refused("not a regular file"),
    ),
    case(
        "run",
        "--tactile-table",
        run!("--tactile-table", "{D}/fifo"),
        Refused("tactile table {D}/fifo: not a regular file"),
    ),
    case(
        "run",
        "--resume",
        run!("--resume", "{D}/no-saved-state"),
        Refused("no-saved-state"),
    ),
    // experiments
    case(
        "experiments",
        "--fmu-dir",
        &[
            "experiments",
            "--fmu-dir",
            "{D}/nofmus",
            "--t-end",
            "0.02",
            "--out",
            "{D}/e0",
        ],
        Refused("{D}/nofmus"),
    ),
    case(
        "experiments",
        "--out",
        &[
            "experiments",
            "--fmu-dir",
            "{FMU_DIR}",
            "--t-end",
            "0.02",
            "--out",
            "{D}/e",
        ],
        Effect("e/summary.txt", ""),
    ),
    case(
        "experiments",
        "--t-end",
        &["experiments", "--t-end", "0", "--out", "{D}/e1"],
        Refused("--t-end"),
    ),
    case(
        "experiments",
        "--rx-sweep",
        &[
            "experiments",
            "--fmu-dir",
            "{FMU_DIR}",
            "--t-end",
            "0.02",
            "--rx-sweep",
            "0.008",
            "--out",
            "{D}/e2",
        ],
        Effect("e2/summary.txt", "first that fails: 0.008 m"),
    ),
    // replay (its own parser: grasp_replay::OPTIONS)
    case(
        "replay",
        "-o",
        &["replay", "rec.csv", "-o", "o.html"],
        Effect("o.html", "<!doctype html>"),
    ),
    case(
        "replay",
        "--out",
        &["replay", "rec.csv", "--out", "out.html"],
        Effect("out.html", "<!doctype html>"),
    ),
    case(
        "replay",
        "--scenario",
        &["replay", "rec.csv", "--scenario", "{D}/fifo"],
        Refused("not a regular file"),
    ),
    case(
        "replay",
        "--law",
        &["replay", "rec.csv", "--law", "7"],
        Refused("--law"),
    ),
    case(
        "replay",
        "--epsilon",
        &["replay", "rec.csv", "--epsilon", "inf"],
        Refused("--epsilon"),
    ),
    case(
        "replay",
        "--mu",
        &["replay", "rec.csv", "--mu", "0"],
        Refused("--mu"),
    ),
    case(
        "replay",
        "--mu-hat",
        &["replay", "rec.csv", "--mu-hat", "0"],
        Refused("--mu-hat"),
    ),
    case(
        "replay",
        "--alpha",
        &["replay", "rec.csv", "--alpha", "100"],
        Refused("--alpha"),
    ),
    case(
        "replay",
        "--tangent-rotation",
        &["replay", "rec.csv", "--tangent-rotation", "4"],
        Refused("--tangent-rotation"),
    ),
    case(
        "replay",
        "--tangent-reference",
        &["replay", "rec.csv", "--tangent-reference", "wrist"],
        Refused("--tangent-reference"),
    ),
    case(
        "replay",
        "--joint-map",
        &["replay", "rec.csv", "--joint-map", "{D}/fifo"],
        Refused("not a regular file"),
    ),
    case(
        "replay",
        "--max-frames",
        &["replay", "rec.csv", "--max-frames", "0"],
        Refused("--max-frames"),
    ),
    case(
        "replay",
        "--title",
        &["replay", "rec.csv", "--title", "Zebra-42", "-o", "t.html"],
        Effect("t.html", "Zebra-42"),
    ),
    // hil: refused before any bus traffic (their effect on a hand: tests/hil and
    // the HIL runner's own tests against the emulator)
    case("hil", "--bus", &["hil", "--bus", "udp:0"], Refused("--bus")),
    case(
        "hil",
        "--controller",
        &["hil", "--controller", "{D}/nofile.fmu"],
        Refused("nofile.fmu"),
    ),
    case(
        "hil",
        "--joint-map",
        &["hil", "--joint-map", "{D}/fifo"],
        Refused("not a regular file"),
    ),
    case(
        "hil",
        "--scenario",
        &["hil", "--scenario", "{D}/fifo"],
        Refused("not a regular file"),
    ),
    case(
        "hil",
        "--device-id",
        &["hil", "--device-id", "99"],
        Refused("--device-id"),
    ),
    case(
        "hil",
        "--tactile-id",
        &["hil", "--tactile-id", "x"],
        Refused("--tactile-id"),
    ),
    case(
        "hil",
        "--period-ms",
        &["hil", "--period-ms", "0"],
        Refused("--period-ms"),
    ),
    case(
        "hil",
        "--periods-timeout",
        &["hil", "--periods-timeout", "0"],
        Refused("--periods-timeout"),
    ),
    case(
        "hil",
        "--duration",
        &["hil", "--duration", "x"],
        Refused("--duration"),
    ),
    case(
        "hil",
        "--cycles",
        &["hil", "--cycles", "x"],
        Refused("--cycles"),
    ),
    case("hil", "--law", &["hil", "--law", "7"], Refused("law")),
    case(
        "hil",
        "--set",
        &["hil", "--set", "no_such_parameter=1"],
        Refused("no_such_parameter"),
    ),
    case(
        "hil",
        "--reference-delta",
        &["hil", "--reference-delta", "1,2"],
        Refused("--reference-delta"),
    ),
    case(
        "hil",
        "--hand",
        &["hil", "--hand", "middle"],
        Refused("--hand"),
    ),
    case(
        "hil",
        "--min-fw",
        &["hil", "--min-fw", "x"],
        Refused("--min-fw"),
    ),
    case(
        "hil",
        "--reply-timeout-ms",
        &["hil", "--reply-timeout-ms", "x"],
        Refused("--reply-timeout-ms"),
    ),
    case(
        "hil",
        "--solver-ok",
        &["hil", "--solver-ok", "x"],
        Refused("--solver-ok"),
    ),
    case(
        "hil",
        "--out",
        &["hil", "--out", "/dev/full"],
        Refused("--out"),
    ),
    case(
        "hil",
        "--report-latency",
        &["hil", "--report-latency", "--bus", "udp:0"],
        Refused("--bus"),
    ),
    case(
        "hil",
        "--busy-poll",
        &["hil", "--busy-poll", "--bus", "udp:0"],
        Refused("--bus"),
    ),
    case(
        "hil",
        "--realtime",
        &["hil", "--realtime", "--rt-priority", "1000"],
        Refused("--rt-priority"),
    ),
    case(
        "hil",
        "--rt-priority",
        &["hil", "--rt-priority", "1000"],
        Refused("--rt-priority"),
    ),
    case("hil", "--cpu", &["hil", "--cpu", "99999"], Refused("--cpu")),
    // frames
    case(
        "frames",
        "--scenario",
        &["frames", "--scenario", "{D}/none.toml"],
        Refused("{D}/none.toml"),
    ),
    case(
        "frames",
        "--seed",
        &["frames", "--seed", "2026", "--keep", "1", "--out", "{D}/f.json"],
        Effect("f.json", "\"candidate\": 218"),
    ),
    case(
        "frames",
        "--samples",
        &["frames", "--samples", "3", "--out", "-"],
        Effect("-", "\"candidates_drawn\": 3"),
    ),
    case(
        "frames",
        "--keep",
        &["frames", "--keep", "0", "--out", "-"],
        Effect("-", "\"frames\": []"),
    ),
    case(
        "frames",
        "--half-width",
        &["frames", "--half-width", "0"],
        Refused("--half-width"),
    ),
    case(
        "frames",
        "--min-joint-margin",
        &["frames", "--min-joint-margin", "-1"],
        Refused("--min-joint-margin"),
    ),
    case(
        "frames",
        "--out",
        &["frames", "--keep", "0", "--out", "/dev/full"],
        Refused("--out"),
    ),
    // mujoco-data
    case(
        "mujoco-data",
        "--scenario",
        &["mujoco-data", "--scenario", "experiment-box", "--out", "-"],
        Effect("-", "\"shape\": \"box\""),
    ),
    case(
        "mujoco-data",
        "--fk-samples",
        &["mujoco-data", "--fk-samples", "100001"],
        Refused("--fk-samples"),
    ),
    case(
        "mujoco-data",
        "--seed",
        &["mujoco-data", "--seed", "77", "--out", "{D}/m.json"],
        Effect("m.json", "\"fk_seed\": 77"),
    ),
    case(
        "mujoco-data",
        "--out",
        &["mujoco-data", "--out", "/dev/full"],
        Refused("--out"),
    ),
];
