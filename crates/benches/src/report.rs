//! `BENCHMARKS.md` from one run's result files: `rust.txt` ([`crate::rows`]), `pinocchio.txt`
//! and `mujoco.txt` (the native anchors), and `machine.txt` (free text from the script: CPU,
//! load, versions), all in one directory.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::fs;
use std::io;
use std::path::Path;

use crate::timing::{ROUND_S, ROUNDS, Timing};

/// The rows and check vectors of one program's output.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Results {
    /// Timed rows in output order: (name, timing).
    pub rows: Vec<(String, Timing)>,
    /// Check vectors by name (39 numbers each).
    pub checks: BTreeMap<String, Vec<f64>>,
    /// `info` lines (library versions).
    pub info: Vec<String>,
}

impl Results {
    /// Parses `row NAME MIN MEDIAN` (the name may contain spaces), `check NAME x1 .. x39` and
    /// `info ...` lines; other lines are ignored.
    pub fn parse(text: &str) -> Results {
        let mut r = Results::default();
        for line in text.lines() {
            if let Some(rest) = line.strip_prefix("row ") {
                let mut it = rest.rsplitn(3, ' ');
                let (med, min, name) = (it.next(), it.next(), it.next());
                if let (Some(Ok(median_us)), Some(Ok(min_us)), Some(name)) =
                    (med.map(str::parse), min.map(str::parse), name)
                {
                    r.rows
                        .push((name.to_string(), Timing { min_us, median_us }));
                }
            } else if let Some(rest) = line.strip_prefix("check ") {
                let mut it = rest.split_whitespace();
                if let Some(name) = it.next() {
                    let v: Vec<f64> = it.filter_map(|x| x.parse().ok()).collect();
                    r.checks.insert(name.to_string(), v);
                }
            } else if let Some(rest) = line.strip_prefix("info ") {
                r.info.push(rest.to_string());
            }
        }
        r
    }

    /// The timing of row `name`.
    pub fn row(&self, name: &str) -> Option<Timing> {
        self.rows.iter().find(|(n, _)| n == name).map(|(_, t)| *t)
    }
}

/// One line of the comparison table: a Rust row against a Pinocchio row (and a MuJoCo row).
struct Comparison {
    quantity: &'static str,
    rust: &'static str,
    pinocchio: &'static str,
    mujoco: &'static str,
    /// The bound on rust / pinocchio, if any (issue 17's where it sets one, else issue 7's).
    target: Option<f64>,
}

const COMPARISONS: [Comparison; 14] = [
    Comparison {
        quantity: "inverse dynamics, one state",
        rust: "ne",
        pinocchio: "rnea",
        mujoco: "kinematics+mj_rne",
        target: Some(0.13),
    },
    Comparison {
        quantity: "inverse dynamics, one state, moving pelvis (issue 12)",
        rust: "ne (moving pelvis)",
        pinocchio: "",
        mujoco: "",
        target: None,
    },
    Comparison {
        quantity: "inverse dynamics, batched, per sample",
        rust: "ne-batch (per sample)",
        pinocchio: "rnea",
        mujoco: "kinematics+mj_rne",
        target: Some(0.03),
    },
    Comparison {
        quantity: "inverse dynamics, Lagrange exact",
        rust: "lagrange-exact",
        pinocchio: "rnea",
        mujoco: "mj_inverse",
        target: None,
    },
    Comparison {
        quantity: "inverse dynamics, M qdd + C qd + G",
        rust: "crba-id (M qdd + C qd + G)",
        pinocchio: "rnea",
        mujoco: "mj_inverse",
        target: None,
    },
    Comparison {
        quantity: "d tau/d theta + d tau/d theta_dot (+ M)",
        rust: "rnea-derivatives (dtau/dq, dtau/dqd, M)",
        pinocchio: "computeRNEADerivatives",
        mujoco: "",
        target: Some(0.33),
    },
    Comparison {
        quantity: "M(q)",
        rust: "crba-M",
        pinocchio: "crba",
        mujoco: "kinematics+mj_crb",
        target: Some(0.5),
    },
    Comparison {
        quantity: "C(q, qd)",
        rust: "crba-C",
        pinocchio: "computeCoriolisMatrix",
        mujoco: "",
        target: Some(1.0),
    },
    Comparison {
        quantity: "C(q, qd) qd + G(q)",
        rust: "ne-bias (C qd + G)",
        pinocchio: "nonLinearEffects",
        mujoco: "",
        target: None,
    },
    Comparison {
        quantity: "G(q), Newton-Euler",
        rust: "ne-G",
        pinocchio: "computeGeneralizedGravity",
        mujoco: "",
        target: None,
    },
    Comparison {
        quantity: "G(q), composite masses",
        rust: "crba-G",
        pinocchio: "computeGeneralizedGravity",
        mujoco: "",
        target: None,
    },
    Comparison {
        quantity: "forward dynamics",
        rust: "crba-fd",
        pinocchio: "aba",
        mujoco: "",
        target: None,
    },
    Comparison {
        quantity: "forward dynamics, articulated-body algorithm",
        rust: "aba",
        pinocchio: "aba",
        mujoco: "",
        target: Some(0.33),
    },
    Comparison {
        quantity: "Jacobian",
        rust: "jacobian (dh-model, head vertex)",
        pinocchio: "computeJointJacobians",
        mujoco: "",
        target: None,
    },
];

fn us(t: Option<Timing>) -> String {
    t.map_or("-".into(), |t| format!("{:.3}", t.min_us))
}

/// Largest absolute difference of two vectors of equal length.
fn max_diff(a: &[f64], b: &[f64]) -> Option<f64> {
    (a.len() == b.len() && !a.is_empty()).then(|| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    })
}

/// The markdown report of one run.
pub fn render(rust: &Results, pin: &Results, mj: &Results, machine: &str) -> String {
    let mut s = String::new();
    let w = &mut s;
    let _ = writeln!(w, "# Benchmarks: spinedyn against Pinocchio and MuJoCo\n");
    let _ = writeln!(
        w,
        "One run of `scripts/bench-anchors.sh`, every program on the same machine, the same model (the default model with all 39 axes free: `spinedyn_benches::bench_model`) and the same 64 states (`states.txt`: |theta| <= 0.3 rad, |qd| <= 1 rad/s, |qdd| <= 4 rad/s^2)."
    );
    let _ = writeln!(
        w,
        "Times are microseconds per call: the minimum (and in the full tables the median) over {ROUNDS} rounds of the mean of a calibrated number of calls (each round at least {} ms; call n uses state n mod 64). The minimum is the estimate of the uncontended cost on a shared machine; ratios are of minima. Pinocchio runs on the exported URDF (39 revolute joints, 26 massless intermediate bodies, exactly the oracle tests' model), MuJoCo on the exported MJCF (13 bodies, 3 hinges each).\n",
        ROUND_S * 1e3
    );
    let _ = writeln!(w, "## Machine\n\n```text\n{}\n```\n", machine.trim_end());
    comparison(w, rust, pin, mj);
    headlines(w, rust);
    targets(w, rust, pin);
    where_the_time_goes(w);
    agreement(w, rust, pin, mj);
    all_rows(w, rust, pin, mj);
    let _ = writeln!(
        w,
        "## Reproduce\n\n```sh\nbash scripts/setup-oracle-env.sh     # the README's test set-up: pinned pin and mujoco wheels\nbash scripts/bench-anchors.sh        # fixtures, native builds, all rows, this file\ncargo bench -p spinedyn-benches      # criterion benches (one group per quantity)\n```"
    );
    s
}

/// The comparison table: each quantity's row of every program, the ratio and its target.
fn comparison(w: &mut String, rust: &Results, pin: &Results, mj: &Results) {
    let _ = writeln!(w, "## Comparison\n");
    let _ = writeln!(
        w,
        "| quantity | spinedyn | us | Pinocchio | us | ratio | target | MuJoCo | us |"
    );
    let _ = writeln!(w, "|---|---|---:|---|---:|---:|---:|---|---:|");
    for c in &COMPARISONS {
        let (r, p, m) = (rust.row(c.rust), pin.row(c.pinocchio), mj.row(c.mujoco));
        let ratio = match (r, p) {
            (Some(r), Some(p)) => format!("{:.2}", r.min_us / p.min_us),
            _ => "-".into(),
        };
        let target = c
            .target
            .map_or(String::new(), |t| match target_met(c.rust, rust, pin) {
                Some(met) => format!("<= {t} {}", met_or_missed(met)),
                None => format!("<= {t} (not measured)"),
            });
        let _ = writeln!(
            w,
            "| {} | `{}` | {} | {} | {} | {} | {} | {} | {} |",
            c.quantity,
            c.rust,
            us(r),
            code_or_empty(c.pinocchio),
            us(p),
            ratio,
            target,
            code_or_empty(c.mujoco),
            us(m)
        );
    }
}

/// A row name in backticks, or nothing for a program without the row.
fn code_or_empty(name: &str) -> String {
    if name.is_empty() {
        String::new()
    } else {
        format!("`{name}`")
    }
}

/// The Lagrange / NE ratio, the moving / fixed pelvis ratio, the whole trial, and the paper's
/// timings for scale.
fn headlines(w: &mut String, rust: &Results) {
    let (ne, lag) = (rust.row("ne"), rust.row("lagrange-exact"));
    if let (Some(ne), Some(moving)) = (ne, rust.row("ne (moving pelvis)")) {
        let _ = writeln!(
            w,
            "\nNewton-Euler on a moving pelvis / on the fixed pelvis: {:.2} (the base start rotates the pelvis's omega, omega_dot and a - g into pelvis axes once per call).",
            moving.min_us / ne.min_us
        );
    }
    if let (Some(ne), Some(lag)) = (ne, lag) {
        let r = lag.min_us / ne.min_us;
        let _ = writeln!(
            w,
            "\nLagrange exact / Newton-Euler: {r:.2} (target <= {MAX_LAGRANGE_OVER_NE}, {}; the paper's Lagrangian took 11.5 x its Newton-Euler).",
            met_or_missed(r <= MAX_LAGRANGE_OVER_NE)
        );
    }
    if let Some(s) = batch_speed_up(rust) {
        let _ = writeln!(
            w,
            "\nBatched NE over 100,000 samples, all cores / one core: {s:.2}x speed-up (target >= {MIN_SPEED_UP}x on 2 cores, {}).",
            met_or_missed(s >= MIN_SPEED_UP)
        );
    }
    if let Some(t) = rust.row("trial-500 (markers to all backends)") {
        let _ = writeln!(
            w,
            "\nOne whole 500-sample trial on one thread (markers -> rigid fits, calibration, inverse kinematics, filtering, differentiation -> NE with joint loads, Lagrange paper mode with energies, Lagrange exact, CRBA): {:.2} ms minimum, {:.2} ms median (target <= {} ms, {}).",
            t.min_us * 1e-3,
            t.median_us * 1e-3,
            MAX_TRIAL_US * 1e-3,
            met_or_missed(t.min_us <= MAX_TRIAL_US)
        );
    }
    let _ = writeln!(
        w,
        "\nFor scale, the paper's timings for one 500-sample trial: Newton-Euler 60 s, Lagrangian 690 s, SimMechanics 5 s (120 ms, 1380 ms and 10 ms per sample).\n"
    );
}

/// Issue 17's speed-up of all cores over one core on 100,000 samples.
const MIN_SPEED_UP: f64 = 1.8;
/// The bound on Lagrange exact over Newton-Euler (the paper's Lagrangian took 11.5 x).
const MAX_LAGRANGE_OVER_NE: f64 = 20.0;

/// The 100,000-sample NE batch's speed-up of all cores over one core; None when the run lacks
/// either row.
fn batch_speed_up(rust: &Results) -> Option<f64> {
    let one = rust.row("ne-batch 100k, 1 thread (per sample)")?;
    let all = rust.row("ne-batch 100k, all cores (per sample)")?;
    Some(one.min_us / all.min_us)
}
/// Issue 17's bound on one whole 500-sample trial (us).
const MAX_TRIAL_US: f64 = 4000.0;

fn met_or_missed(met: bool) -> &'static str {
    if met { "met" } else { "MISSED" }
}

/// Whether the run meets the issue-17 target of `row`; None when the run lacks its rows.
fn target_met(row: &str, rust: &Results, pin: &Results) -> Option<bool> {
    match row {
        "ne-batch 100k" => Some(batch_speed_up(rust)? >= MIN_SPEED_UP),
        "trial-500 (markers to all backends)" => Some(rust.row(row)?.min_us <= MAX_TRIAL_US),
        _ => {
            let c = COMPARISONS.iter().find(|c| c.rust == row)?;
            let (r, p) = (rust.row(row)?, pin.row(c.pinocchio)?);
            Some(r.min_us / p.min_us <= c.target?)
        }
    }
}

/// Issue 17's speed table, each target met or missed, with the reason of a miss
/// ([`crate::profile_notes::TARGETS`]).
fn targets(w: &mut String, rust: &Results, pin: &Results) {
    let _ = writeln!(
        w,
        "## Targets of issue 17
"
    );
    for t in &crate::profile_notes::TARGETS {
        let verdict = match target_met(t.row, rust, pin) {
            Some(true) => "met".to_string(),
            Some(false) => format!("MISSED: {}", t.missed_because),
            None => "not measured in this run".to_string(),
        };
        let _ = writeln!(w, "- `{}` {}: {verdict}", t.row, t.bound);
    }
    let _ = writeln!(w);
}

/// The profiles and estimated limits of [`crate::profile_notes::WHERE_THE_TIME_GOES`].
fn where_the_time_goes(w: &mut String) {
    let _ = writeln!(
        w,
        "## Where the time goes

perf cpu-clock samples of `cargo run --release -p spinedyn-benches --example count_calls ROW CALLS` (measured by hand; the text is in `crates/benches/src/profile_notes.rs`).

| row | profile | estimated physical limit |
|---|---|---|"
    );
    for (row, profile, limit) in &crate::profile_notes::WHERE_THE_TIME_GOES {
        let _ = writeln!(w, "| {row} | {profile} | {limit} |");
    }
    let _ = writeln!(w);
}

/// Every row of every program.
fn all_rows(w: &mut String, rust: &Results, pin: &Results, mj: &Results) {
    for (title, r) in [
        ("spinedyn (Rust)", rust),
        ("Pinocchio", pin),
        ("MuJoCo", mj),
    ] {
        let _ = writeln!(w, "## All rows: {title}\n");
        for i in &r.info {
            let _ = writeln!(w, "{i}\n");
        }
        let _ = writeln!(w, "| row | min us | median us |\n|---|---:|---:|");
        for (name, t) in &r.rows {
            let _ = writeln!(w, "| `{name}` | {:.3} | {:.3} |", t.min_us, t.median_us);
        }
        let _ = writeln!(w);
    }
}

/// The cross-check of state 0: each program's torques against Pinocchio's rnea.
fn agreement(w: &mut String, rust: &Results, pin: &Results, mj: &Results) {
    let _ = writeln!(
        w,
        "## Agreement on state 0 (max |difference|, N m or rad/s^2)\n"
    );
    let Some(rnea) = pin.checks.get("rnea") else {
        let _ = writeln!(w, "(no Pinocchio check)\n");
        return;
    };
    let _ = writeln!(w, "| vector | vs Pinocchio `rnea` |\n|---|---:|");
    let mut line = |name: &str, v: Option<&Vec<f64>>, reference: &[f64]| {
        if let Some(d) = v.and_then(|v| max_diff(v, reference)) {
            let _ = writeln!(w, "| {name} | {d:.1e} |");
        }
    };
    for name in ["ne", "ne-batch", "lagrange-exact", "crba"] {
        line(name, rust.checks.get(name), rnea);
    }
    line("MuJoCo mj_inverse", mj.checks.get("mj_inverse"), rnea);
    let fd = rust.checks.get("crba-fd");
    if let Some(d) = fd
        .zip(pin.checks.get("aba"))
        .and_then(|(f, a)| max_diff(f, a))
    {
        let _ = writeln!(
            w,
            "| crba forward dynamics vs Pinocchio `aba` (on the NE / rnea torques) | {d:.1e} |"
        );
    }
    if let Some(d) = rust
        .checks
        .get("aba")
        .zip(pin.checks.get("aba"))
        .and_then(|(f, a)| max_diff(f, a))
    {
        let _ = writeln!(
            w,
            "| aba forward dynamics vs Pinocchio `aba` (on the NE / rnea torques) | {d:.1e} |"
        );
    }
    let _ = writeln!(w);
}

/// Reads `dir/{rust,pinocchio,mujoco,machine}.txt` and writes the report to `out`.
///
/// # Errors
/// When a result file cannot be read or the report written.
pub fn write_report(dir: &Path, out: &Path) -> io::Result<()> {
    let read = |f: &str| fs::read_to_string(dir.join(f));
    let text = render(
        &Results::parse(&read("rust.txt")?),
        &Results::parse(&read("pinocchio.txt")?),
        &Results::parse(&read("mujoco.txt")?),
        &read("machine.txt").unwrap_or_default(),
    );
    fs::write(out, text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn result_lines_parse_back() {
        let r = Results::parse(
            "info x 1\nrow crba-id (M qdd + C qd + G) 1.5 2.5\ncheck ne 1 -2e-3\njunk\n",
        );
        assert_eq!(r.info, vec!["x 1".to_string()]);
        assert_eq!(
            r.row("crba-id (M qdd + C qd + G)"),
            Some(Timing {
                min_us: 1.5,
                median_us: 2.5
            })
        );
        assert_eq!(r.checks["ne"], vec![1.0, -2e-3]);
    }

    #[test]
    fn the_derivative_row_and_the_multicore_speed_up_are_reported() {
        // 6 us vs 24 us: 0.25 <= 0.33 met; 0.3 / 0.16 us per sample: 1.88x >= 1.8 met.
        let rust = Results::parse(
            "row rnea-derivatives (dtau/dq, dtau/dqd, M) 6 7\nrow ne-batch 100k, 1 thread (per sample) 0.3 0.3\nrow ne-batch 100k, all cores (per sample) 0.16 0.2\n",
        );
        let pin = Results::parse("row computeRNEADerivatives 24 25\n");
        let md = render(&rust, &pin, &Results::default(), "cpu");
        assert!(md.contains("| 0.25 | <= 0.33 met |"), "{md}");
        assert!(
            md.contains("1.88x speed-up (target >= 1.8x on 2 cores, met)"),
            "{md}"
        );
    }

    #[test]
    fn ratios_and_targets_are_reported() {
        // ne 0.48 us vs rnea 4 us: ratio 0.12 <= 0.13 (met); crba-M 3 vs crba 4: 0.75 > 0.5.
        let rust = Results::parse("row ne 0.48 1\nrow crba-M 3 3\n");
        let pin = Results::parse("row rnea 4 4\nrow crba 4 4\n");
        let md = render(&rust, &pin, &Results::default(), "cpu");
        assert!(md.contains("| 0.12 | <= 0.13 met |"), "{md}");
        assert!(md.contains("| 0.75 | <= 0.5 MISSED |"), "{md}");
        assert!(md.contains("- `ne` <= 0.13x rnea: met"), "{md}");
    }

    #[test]
    fn a_missed_target_names_its_reason_and_an_absent_row_says_so() {
        // trial 5 ms > 4 ms; NE over 100k: 0.3 / 0.2 = 1.5x < 1.8x; aba 4 / 10 = 0.4 > 0.33.
        let rust = Results::parse(
            "row trial-500 (markers to all backends) 5000 5100\nrow ne-batch 100k, 1 thread (per sample) 0.3 0.3\nrow ne-batch 100k, all cores (per sample) 0.2 0.2\nrow aba 4 4\n",
        );
        let pin = Results::parse("row aba 10 10\n");
        let md = render(&rust, &pin, &Results::default(), "cpu");
        for t in &crate::profile_notes::TARGETS[3..] {
            let line = format!("- `{}` {}: MISSED: {}", t.row, t.bound, t.missed_because);
            assert!(md.contains(&line), "{line}\n{md}");
        }
        assert!(
            md.contains("- `ne` <= 0.13x rnea: not measured in this run"),
            "{md}"
        );
        assert!(md.contains("## Where the time goes"), "{md}");
    }

    #[test]
    fn the_moving_pelvis_row_and_its_ratio_to_the_fixed_one_are_reported() {
        let rust = Results::parse("row ne 1 1\nrow ne (moving pelvis) 1.1 1.2\n");
        let md = render(&rust, &Results::default(), &Results::default(), "cpu");
        assert!(
            md.contains("| `ne (moving pelvis)` | 1.100 |  | - |"),
            "{md}"
        );
        assert!(md.contains("on the fixed pelvis: 1.10"), "{md}");
    }
}
