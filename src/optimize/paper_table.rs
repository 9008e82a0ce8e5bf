//! The paper's Table 1 (DESIGN.md section 5), for comparison beside our results.

use serde::Serialize;

#[derive(Clone, Copy, Debug, Serialize)]
pub struct PaperRow {
    pub keyframes: usize,
    pub variables: usize,
    pub constraints: usize,
    pub objective_before: f64,
    pub objective_after: f64,
    /// The paper's "average force acting on the root".
    pub mean_root_force_before: f64,
    pub mean_root_force_after: f64,
}

const fn row(k: usize, v: usize, c: usize, ob: f64, oa: f64, fb: f64, fa: f64) -> PaperRow {
    PaperRow {
        keyframes: k,
        variables: v,
        constraints: c,
        objective_before: ob,
        objective_after: oa,
        mean_root_force_before: fb,
        mean_root_force_after: fa,
    }
}

/// Rows for M1 .. M7.
pub const PAPER_TABLE_1: [(&str, PaperRow); 7] = [
    ("M1", row(5, 264, 89, 3.88e3, 5.27e1, 25.4, 2.96)),
    ("M2", row(7, 350, 125, 8.66e4, 1.82e3, 120.0, 17.4)),
    ("M3", row(8, 393, 143, 6.40e4, 4.57e3, 103.0, 27.5)),
    ("M4", row(9, 436, 161, 1.44e5, 1.27e4, 154.0, 46.0)),
    ("M5", row(11, 522, 197, 4.48e5, 1.21e4, 273.0, 44.9)),
    ("M6", row(11, 522, 197, 1.61e5, 5.05e3, 163.0, 29.0)),
    ("M7", row(13, 595, 233, 4.15e5, 4.08e4, 262.0, 82.4)),
];

/// The paper's row for a move id.
pub fn paper_row(id: &str) -> Option<PaperRow> {
    PAPER_TABLE_1.iter().find(|(m, _)| m.eq_ignore_ascii_case(id)).map(|(_, r)| *r)
}
