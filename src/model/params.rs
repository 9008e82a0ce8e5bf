//! The parameter set: everything about the body a user may change, in one validated, serialisable value.

use crate::json;
use crate::limits::{GRAVITY_RANGE, MAX_SEGMENT_INERTIA, MAX_SEGMENT_LENGTH, MAX_SEGMENT_MASS};
use crate::text::{short, without_bom};
use serde::{Deserialize, Serialize};
use std::fmt;

use super::anthropometry as anthro;
use super::segments::{seg, segment_index, NSEG, SEGMENT_NAMES};

/// Format tag of parameter files.
pub const PARAMS_FORMAT: &str = "salto-params/1";

/// The names [`ParameterSet::preset`] knows, shared by the command line and the page.
pub const PRESETS: [&str; 2] = ["paper", "thigh+50"];

/// Mass, principal moments of inertia about the centre of mass (segment axes x, y, z) and length of one segment.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentParams {
    pub name: String,
    /// kg
    pub mass: f64,
    /// kg m^2, about the segment's x (left), y (along the segment), z (forward) axes through its centre of mass.
    #[serde(deserialize_with = "json::three")]
    pub inertia: [f64; 3],
    /// m, from the proximal joint to the distal end (for the foot: heel to toe).
    pub length: f64,
}

/// The whole body's parameters. Valid values come only from [`ParameterSet::validate`] (which `from_json` runs).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterSet {
    pub format: String,
    /// m/s^2, world frame (y up).
    #[serde(deserialize_with = "json::three")]
    pub gravity: [f64; 3],
    /// m, between the hip joint centres.
    pub hip_width: f64,
    /// m, between the shoulder joint centres.
    pub shoulder_width: f64,
    /// One entry per segment, in the tree order of `SEGMENT_NAMES`.
    #[serde(deserialize_with = "json::objects")]
    pub segments: Vec<SegmentParams>,
}

/// A parameter that is not physically possible, naming the segment (if any) and the field.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    pub segment: Option<String>,
    pub field: String,
    pub problem: String,
    /// The problem as data, for a page that words it in its own language.
    pub reason: ParamReason,
}

/// What is wrong with a parameter's value; `Other` for a file's structure (its format, names and order), which
/// only the English message words.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ParamReason {
    NotFinite,
    NotPositive {
        value: f64,
    },
    TooLarge {
        value: f64,
        max: f64,
        unit: &'static str,
    },
    /// A principal moment larger than the other two together (`axis` x, y or z).
    Inertia {
        axis: char,
    },
    Other,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.segment {
            Some(s) => write!(f, "segment '{s}', {}: {}", self.field, self.problem),
            None => write!(f, "{}: {}", self.field, self.problem),
        }
    }
}

impl std::error::Error for ParamError {}

fn err(segment: Option<&str>, field: &str, problem: String) -> ParamError {
    err_for(segment, field, problem, ParamReason::Other)
}

fn err_for(segment: Option<&str>, field: &str, problem: String, reason: ParamReason) -> ParamError {
    ParamError { segment: segment.map(str::to_owned), field: field.to_owned(), problem, reason }
}

/// Positive, finite and at most `max` (a physically sensible size; `unit` for the message).
fn sized(segment: Option<&str>, field: &str, x: f64, max: f64, unit: &'static str) -> Result<(), ParamError> {
    positive(segment, field, x)?;
    if x > max {
        let reason = ParamReason::TooLarge { value: x, max, unit };
        return Err(err_for(segment, field, format!("must be at most {max} {unit}, got {}", short(x)), reason));
    }
    Ok(())
}

fn positive(segment: Option<&str>, field: &str, x: f64) -> Result<(), ParamError> {
    if !x.is_finite() {
        Err(err_for(segment, field, format!("must be a finite number, got {x}"), ParamReason::NotFinite))
    } else if x <= 0.0 {
        Err(err_for(
            segment,
            field,
            format!("must be positive, got {}", short(x)),
            ParamReason::NotPositive { value: x },
        ))
    } else {
        Ok(())
    }
}

impl Default for ParameterSet {
    /// The paper's body: Table 2 masses and inertias, de Leva's head, lengths for 1.70 m.
    fn default() -> Self {
        let lengths = anthro::default_lengths();
        let mass_inertia = anthro::default_mass_inertia();
        let segments = (0..NSEG)
            .map(|i| SegmentParams {
                name: SEGMENT_NAMES[i].to_owned(),
                mass: mass_inertia[i].0,
                inertia: mass_inertia[i].1,
                length: lengths[i],
            })
            .collect();
        Self {
            format: PARAMS_FORMAT.to_owned(),
            gravity: [0.0, -9.81, 0.0],
            hip_width: anthro::HIP_WIDTH,
            shoulder_width: anthro::SHOULDER_WIDTH,
            segments,
        }
    }
}

impl ParameterSet {
    /// Parses and validates a parameter file. Segments may be listed in any order; each must appear once.
    pub fn from_json(text: &str) -> Result<Self, ParamError> {
        let not_json = |e: serde_json::Error| err(None, "parameter file", e.to_string());
        let mut reader = serde_json::Deserializer::from_str(without_bom(text));
        let mut p: Self = json::object(&mut reader).map_err(not_json)?;
        reader.end().map_err(not_json)?;
        p.sort_segments()?;
        p.validate()?;
        Ok(p)
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("parameter sets always serialise")
    }

    /// Puts the segments into tree order, rejecting unknown, duplicated and missing names.
    fn sort_segments(&mut self) -> Result<(), ParamError> {
        let mut slots: [Option<SegmentParams>; NSEG] = Default::default();
        for s in self.segments.drain(..) {
            let i = segment_index(&s.name).ok_or_else(|| {
                err(Some(&s.name), "name", format!("unknown segment; expected one of {}", SEGMENT_NAMES.join(", ")))
            })?;
            if slots[i].is_some() {
                return Err(err(Some(&s.name), "name", "listed twice".into()));
            }
            slots[i] = Some(s);
        }
        for (i, slot) in slots.into_iter().enumerate() {
            let s = slot.ok_or_else(|| err(Some(SEGMENT_NAMES[i]), "name", "missing from the parameter set".into()))?;
            self.segments.push(s);
        }
        Ok(())
    }

    /// Checks that the parameters describe a physically possible body.
    pub fn validate(&self) -> Result<(), ParamError> {
        if self.format != PARAMS_FORMAT {
            return Err(err(None, "format", format!("expected \"{PARAMS_FORMAT}\", got \"{}\"", self.format)));
        }
        if let Some(g) = self.gravity.iter().find(|g| !g.is_finite()) {
            return Err(err(None, "gravity", format!("must be finite, got {g}")));
        }
        let [gx, gy, gz] = self.gravity;
        if gx != 0.0 || gz != 0.0 || gy >= 0.0 {
            return Err(err(
                None,
                "gravity",
                format!("must point straight down, [0, -g, 0], got [{}, {}, {}]", short(gx), short(gy), short(gz)),
            ));
        }
        let (lo, hi) = GRAVITY_RANGE;
        if !(lo..=hi).contains(&-gy) {
            return Err(err(
                None,
                "gravity",
                format!("must be from {lo} to {hi} m/s^2 in magnitude, got {}", short(-gy)),
            ));
        }
        sized(None, "hip_width", self.hip_width, MAX_SEGMENT_LENGTH, "m")?;
        sized(None, "shoulder_width", self.shoulder_width, MAX_SEGMENT_LENGTH, "m")?;
        if self.segments.len() != NSEG {
            return Err(err(None, "segments", format!("expected {NSEG} segments, got {}", self.segments.len())));
        }
        for (i, s) in self.segments.iter().enumerate() {
            let name = Some(s.name.as_str());
            if s.name != SEGMENT_NAMES[i] {
                return Err(err(name, "name", format!("expected '{}' at position {i}", SEGMENT_NAMES[i])));
            }
            sized(name, "mass", s.mass, MAX_SEGMENT_MASS, "kg")?;
            sized(name, "length", s.length, MAX_SEGMENT_LENGTH, "m")?;
            for (axis, &moment) in ["inertia[x]", "inertia[y]", "inertia[z]"].iter().zip(&s.inertia) {
                sized(name, axis, moment, MAX_SEGMENT_INERTIA, "kg m^2")?;
            }
            check_triangle_inequality(s)?;
        }
        Ok(())
    }

    /// Total body mass (kg).
    pub fn total_mass(&self) -> f64 {
        self.segments.iter().map(|s| s.mass).sum()
    }

    /// Height of the vertex above the soles in the reference pose (m).
    pub fn standing_height(&self) -> f64 {
        let l = |i: usize| self.segments[i].length;
        anthro::FOOT_SOLE_BELOW_ANKLE * l(seg::FOOT_L)
            + [seg::SHANK_L, seg::THIGH_L, seg::PELVIS, seg::ABDOMEN, seg::THORAX, seg::HEAD].map(l).iter().sum::<f64>()
    }

    /// A named set of [`PRESETS`]: `paper` (the default body), `thigh+50` (the paper's second body).
    pub fn preset(name: &str) -> Result<Self, String> {
        match name {
            "paper" => Ok(Self::default()),
            "thigh+50" => Self::default().with_thighs_scaled(1.5).map_err(|e| e.to_string()),
            other => Err(format!("preset must be one of {}, got '{other}'", PRESETS.join(", "))),
        }
    }

    /// The paper's second body (section 6.1): both thighs' mass and inertia times `factor` (1.5: "thigh +50%").
    pub fn with_thighs_scaled(&self, factor: f64) -> Result<Self, ParamError> {
        positive(None, "factor", factor)?;
        let mut out = self.clone();
        for s in out.segments.iter_mut().filter(|s| s.name.starts_with("thigh")) {
            s.mass *= factor;
            s.inertia = s.inertia.map(|i| i * factor);
        }
        out.validate()?;
        Ok(out)
    }

    /// Nominal stature (m): the standing height scaled so that the default body measures `anthropometry::STATURE`
    /// (the model has no neck between C7 and the suprasternale, so its vertex sits a little low).
    pub fn stature(&self) -> f64 {
        self.standing_height() * anthro::STATURE / Self::default().standing_height()
    }

    /// The same body scaled to another stature and mass: lengths by the height ratio, masses by the mass ratio,
    /// inertias by both (mass times length squared).
    pub fn scaled(&self, height: f64, mass: f64) -> Result<Self, ParamError> {
        positive(None, "height", height)?;
        positive(None, "mass", mass)?;
        let lr = height / self.stature();
        let mr = mass / self.total_mass();
        let mut out = self.clone();
        out.hip_width *= lr;
        out.shoulder_width *= lr;
        for s in &mut out.segments {
            s.mass *= mr;
            s.length *= lr;
            s.inertia = s.inertia.map(|i| i * mr * lr * lr);
        }
        out.validate()?;
        Ok(out)
    }
}

/// A rigid body's principal moments satisfy I_a <= I_b + I_c for every ordering (equality: a flat lamina).
fn check_triangle_inequality(s: &SegmentParams) -> Result<(), ParamError> {
    let [a, b, c] = s.inertia;
    // Relative slack for values that went through decimal text.
    let slack = 1e-12 * (a + b + c);
    for (big, x, y, axis) in [(a, b, c, 'x'), (b, a, c, 'y'), (c, a, b, 'z')] {
        if big > x + y + slack {
            return Err(err_for(
                Some(&s.name),
                "inertia",
                format!(
                    "principal moments [{a}, {b}, {c}] are not physically possible: the {axis} moment exceeds the sum \
                     of the other two (triangle inequality)"
                ),
                ParamReason::Inertia { axis },
            ));
        }
    }
    Ok(())
}
