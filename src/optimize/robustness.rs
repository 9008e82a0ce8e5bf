//! The paper's central claim, measured: its model converges whatever the move, the mass errors and the timing
//! errors, where the classic model does not. Each trial scales every segment's mass and inertia by its own random
//! factor in [1 - MASS_SPREAD, 1 + MASS_SPREAD] and shifts every interior keyframe time by up to TIME_SPREAD of
//! the smaller gap beside it; then each model optimises the perturbed move. Seeded and reproducible.

use serde::Serialize;

use super::run::{optimize_move, ModelChoice};
use super::sqp::{Options, VIOLATION_TOL};
use crate::model::{Body, ParameterSet};
use crate::motion::{library_move, Move, PAPER_MOVES};

pub const MASS_SPREAD: f64 = 0.3;
pub const TIME_SPREAD: f64 = 0.2;
/// The classic model's bounds the paper found workable for M1 and for M7.
pub const CLASSIC_EPSILONS: [f64; 2] = [10.0, 500.0];

/// SplitMix64: small, seedable, the same on every platform.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A perturbed body: every segment's mass and inertia times its own factor.
pub fn perturb_body(p: &ParameterSet, rng: &mut Rng) -> ParameterSet {
    let mut out = p.clone();
    for s in &mut out.segments {
        let f = rng.uniform(1.0 - MASS_SPREAD, 1.0 + MASS_SPREAD);
        s.mass *= f;
        s.inertia = s.inertia.map(|i| i * f);
    }
    out
}

/// A move with every interior keyframe time shifted by up to TIME_SPREAD of its smaller neighbouring gap (so the
/// order is kept).
pub fn perturb_times(m: &Move, rng: &mut Rng) -> Result<Move, String> {
    let mut spec = m.spec.clone();
    let t = &m.times;
    for k in 1..t.len() - 1 {
        let gap = (t[k] - t[k - 1]).min(t[k + 1] - t[k]);
        spec.keyframes[k].t = t[k] + rng.uniform(-TIME_SPREAD, TIME_SPREAD) * gap;
    }
    Ok(Move::from_spec(spec)?)
}

#[derive(Clone, Debug, Serialize)]
pub struct RobustnessRow {
    #[serde(rename = "move")]
    pub move_id: String,
    pub model: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub epsilon: Option<f64>,
    pub trials: usize,
    /// Share of trials that ended solved (converged or stalled) with every constraint met.
    pub success_rate: f64,
    /// Median over trials of the final Newton objective (eq. 1) and of the time (s).
    pub median_objective: f64,
    pub median_seconds: f64,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

/// Runs `trials` perturbed trials of every move with the paper model and the classic model at each of
/// `CLASSIC_EPSILONS`. `options` makes fresh solver options per run; `report` hears of each finished run.
pub fn robustness(
    trials: usize,
    seed: u64,
    options: &dyn Fn() -> Options,
    report: &mut dyn FnMut(&str, &str, usize, bool),
) -> Result<Vec<RobustnessRow>, String> {
    let base = ParameterSet::default();
    let mut choices = vec![ModelChoice::Paper];
    choices.extend(CLASSIC_EPSILONS.iter().map(|&epsilon| ModelChoice::Classic { epsilon }));
    let mut rows = vec![];
    for (mi, &id) in PAPER_MOVES.iter().enumerate() {
        let m = library_move(id)?;
        // The same perturbed trials for every model.
        let perturbed: Vec<(Body, Move)> = (0..trials)
            .map(|k| {
                let mut rng = Rng::new(seed ^ ((mi as u64) << 32) ^ k as u64);
                let body = Body::new(&perturb_body(&base, &mut rng)).map_err(|e| e.to_string())?;
                Ok((body, perturb_times(&m, &mut rng)?))
            })
            .collect::<Result<_, String>>()?;
        for &choice in &choices {
            let (mut ok, mut objectives, mut seconds) = (0, vec![], vec![]);
            for (k, (body, pm)) in perturbed.iter().enumerate() {
                let r = optimize_move(pm, body, choice, &options(), &mut |_| {})?.report;
                let success = r.solved && r.max_violation <= VIOLATION_TOL;
                ok += usize::from(success);
                objectives.push(r.objective_after);
                seconds.push(r.seconds);
                report(id, &r.model, k, success);
            }
            let (model, epsilon) = match choice {
                ModelChoice::Paper => ("paper", None),
                ModelChoice::Classic { epsilon } => ("classic", Some(epsilon)),
                ModelChoice::Physical => ("physical", None),
            };
            rows.push(RobustnessRow {
                move_id: id.to_owned(),
                model: model.to_owned(),
                epsilon,
                trials,
                success_rate: ok as f64 / trials.max(1) as f64,
                median_objective: median(objectives),
                median_seconds: median(seconds),
            });
        }
    }
    Ok(rows)
}
