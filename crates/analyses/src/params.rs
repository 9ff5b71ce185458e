//! The parameter sets of the sensitivity analysis (Appendix C, Table 3) and the paper's results.
//!
//! A set scales, per segment k, the mass and inertia tensor by one factor ("mass-inertia
//! parameters", varied together) and the COM and superior joint coordinates (a_3k, d_3k) by
//! another ("geometric parameters"), through [`Model::scaled_per_segment`]. Sets 1-8 use one
//! factor for all segments; sets 9 and 10 draw each segment's factors independently from
//! {-10 %, 0, +10 %} (the paper's "random 1a/1b, 2a/2b"), here from a seeded [`SplitMix64`]:
//! the paper's draws are not published, so sets 9 and 10 cannot reproduce its numbers.

use serde::Serialize;

use dh_model::{Model, NUM_SEGMENTS};

use crate::rng::SplitMix64;

/// The seed of the random sets 9 and 10 unless one is given.
pub const DEFAULT_SEED: u64 = 2013;

/// The four torque peaks of Table 3, in its column order.
pub const PEAK_COLUMNS: [&str; 4] = ["C7-TH FE", "C7-TH LB", "L5-PV FE", "L5-PV LB"];
/// Zero-based axis indices of the four columns: the key axes of the paper's constellation
/// (`ConstraintMap::key_axes` of Table 1's modes: L5-PV FE, L5-PV LB, C7-TH FE, C7-TH LB),
/// the cervical pair first as in Table 3 (axes 19, 21, 1, 3 of the paper).
pub fn peak_axes() -> [usize; 4] {
    static AXES: std::sync::LazyLock<[usize; 4]> = std::sync::LazyLock::new(|| {
        let key = dh_model::ConstraintMap::new(&dh_model::Constellation::Paper.modes()).key_axes();
        [key[2], key[3], key[0], key[1]]
    });
    *AXES
}

/// How a row of Table 3 varies one group of parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Variation {
    /// Every segment by the same percentage.
    Uniform(f64),
    /// Each segment by -10, 0 or +10 % at random.
    Random,
}

/// One row of Table 3: the variation and the published peak ratios.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Table3Row {
    /// Set number 1..10.
    pub set: u8,
    /// Variation of the mass-inertia parameters.
    pub mass_inertia: Variation,
    /// Variation of the geometric parameters.
    pub geometric: Variation,
    /// Peak ratios to the original parameters, columns as [`PEAK_COLUMNS`].
    pub ratios: [f64; 4],
}

const fn row(
    set: u8,
    mass_inertia: Variation,
    geometric: Variation,
    ratios: [f64; 4],
) -> Table3Row {
    Table3Row {
        set,
        mass_inertia,
        geometric,
        ratios,
    }
}

use Variation::{Random, Uniform};

/// Table 3 of the paper, transcribed: C7-TH FE, C7-TH LB, L5-PV FE, L5-PV LB peak ratios.
#[rustfmt::skip]
pub const TABLE3: [Table3Row; 10] = [
    row(1, Uniform(10.0), Uniform(0.0), [1.132, 1.137, 1.105, 1.112]),
    row(2, Uniform(0.0), Uniform(10.0), [1.152, 1.160, 1.121, 1.129]),
    row(3, Uniform(-10.0), Uniform(0.0), [0.904, 0.887, 0.928, 0.912]),
    row(4, Uniform(0.0), Uniform(-10.0), [0.879, 0.872, 0.908, 0.899]),
    row(5, Uniform(10.0), Uniform(10.0), [1.270, 1.287, 1.227, 1.238]),
    row(6, Uniform(10.0), Uniform(-10.0), [0.941, 0.929, 0.950, 0.959]),
    row(7, Uniform(-10.0), Uniform(10.0), [1.039, 1.053, 1.035, 1.025]),
    row(8, Uniform(-10.0), Uniform(-10.0), [0.770, 0.760, 0.829, 0.797]),
    row(9, Random, Random, [0.892, 0.899, 0.925, 0.944]),
    row(10, Random, Random, [1.107, 1.099, 1.063, 1.063]),
];

/// A parameter set: per-segment scale factors (1 = unchanged).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ParameterSet {
    /// A short label, e.g. `set 5 (+10 %, +10 %)`.
    pub label: String,
    /// Factor on segment k's mass and inertia tensor.
    pub mass_inertia: [f64; NUM_SEGMENTS],
    /// Factor on segment k's COM and superior joint coordinates.
    pub geometry: [f64; NUM_SEGMENTS],
}

impl ParameterSet {
    /// The same factors for every segment.
    pub fn uniform(label: impl Into<String>, mass_inertia: f64, geometry: f64) -> ParameterSet {
        ParameterSet {
            label: label.into(),
            mass_inertia: [mass_inertia; NUM_SEGMENTS],
            geometry: [geometry; NUM_SEGMENTS],
        }
    }

    /// The original parameters (all factors 1).
    pub fn original() -> ParameterSet {
        ParameterSet::uniform("original", 1.0, 1.0)
    }

    /// Each segment's factors drawn independently from {1 - step, 1, 1 + step}.
    pub fn random_three_level(
        label: impl Into<String>,
        step: f64,
        rng: &mut SplitMix64,
    ) -> ParameterSet {
        let mut draw = || 1.0 + step * (rng.below(3) as f64 - 1.0);
        let mass_inertia = std::array::from_fn(|_| draw());
        let geometry = std::array::from_fn(|_| draw());
        ParameterSet {
            label: label.into(),
            mass_inertia,
            geometry,
        }
    }

    /// The model with these factors applied.
    pub fn apply(&self, model: &Model) -> Model {
        model.scaled_per_segment(&self.mass_inertia, &self.geometry)
    }
}

/// The ten sets of Table 3: sets 1-8 as published, 9 and 10 drawn from `seed` (streams 9
/// and 10 of [`SplitMix64::stream`]).
pub fn table3_sets(seed: u64) -> Vec<ParameterSet> {
    TABLE3
        .iter()
        .map(|r| {
            let pct = |v: Variation| match v {
                Uniform(p) => format!("{p:+.0} %"),
                Random => "random".to_string(),
            };
            let label = format!(
                "set {} ({}, {})",
                r.set,
                pct(r.mass_inertia),
                pct(r.geometric)
            );
            match (r.mass_inertia, r.geometric) {
                (Uniform(m), Uniform(g)) => {
                    ParameterSet::uniform(label, 1.0 + m / 100.0, 1.0 + g / 100.0)
                }
                _ => ParameterSet::random_three_level(
                    label,
                    0.1,
                    &mut SplitMix64::stream(seed, u64::from(r.set)),
                ),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_peak_axes_are_the_named_columns() {
        let names = peak_axes().map(|a| dh_model::axis_name(a).replace('_', " "));
        assert_eq!(names, PEAK_COLUMNS.map(str::to_string));
    }

    #[test]
    fn sets_one_to_eight_follow_the_table_and_random_sets_use_three_levels() {
        let sets = table3_sets(DEFAULT_SEED);
        assert_eq!(sets.len(), 10);
        assert_eq!(sets[4].mass_inertia, [1.1; NUM_SEGMENTS]);
        assert_eq!(sets[7].geometry, [0.9; NUM_SEGMENTS]);
        assert_eq!(sets[1].mass_inertia, [1.0; NUM_SEGMENTS]);
        for s in &sets[8..] {
            let levels = s.mass_inertia.iter().chain(&s.geometry);
            assert!(
                levels.clone().all(|&f| f == 0.9 || f == 1.0 || f == 1.1),
                "{s:?}"
            );
            // 26 draws from three levels all equal has probability 3^-25: they vary.
            assert!(levels.clone().any(|&f| f != s.mass_inertia[0]));
        }
        assert_ne!(sets[8], sets[9]);
        assert_eq!(table3_sets(DEFAULT_SEED), sets);
        assert_ne!(table3_sets(DEFAULT_SEED + 1)[8], sets[8]);
    }

    #[test]
    fn applying_a_set_scales_the_model() {
        let m = Model::default_model();
        let s = &table3_sets(DEFAULT_SEED)[4];
        let scaled = s.apply(&m);
        // Independent route: the model's own uniform scaling.
        assert_eq!(scaled, m.scaled(1.1, 1.1));
        assert_eq!(ParameterSet::original().apply(&m), m);
    }
}
