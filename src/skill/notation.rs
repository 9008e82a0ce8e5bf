//! FIG trampoline notation: the number of quarter somersaults, one figure per somersault for the half twists done
//! in it (`-` or `0` for none), then the shape: `o` tuck, `<` pike, `/` straight ("4 2 /", "8 1 1 <", "811<").
//! The Code of Points writes one figure per somersault; a last, partial somersault (quarters not a multiple of
//! four) may have its own figure or share the previous one's ("5 1 o", a barani ball-out, or "5 0 1 o").

use serde::Serialize;

use crate::limits::{MAX_NOTATION_CHARS, MAX_SKILL_QUARTERS};

/// The body's shape through the somersaults.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Shape {
    Tuck,
    Pike,
    Straight,
}

impl Shape {
    /// The notation's symbol.
    pub fn symbol(self) -> char {
        match self {
            Shape::Tuck => 'o',
            Shape::Pike => '<',
            Shape::Straight => '/',
        }
    }

    fn from_symbol(c: char) -> Option<Self> {
        [Shape::Tuck, Shape::Pike, Shape::Straight].into_iter().find(|s| s.symbol() == c)
    }
}

/// A skill as the notation gives it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Skill {
    /// Quarter somersaults (4: one somersault).
    pub quarters: u32,
    /// Half twists in each somersault, the first first.
    pub half_twists: Vec<u32>,
    pub shape: Shape,
}

/// What is wrong with a notation, as data (for a page that words it) with English words for the command line.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum NotationError {
    Empty,
    TooLong {
        chars: usize,
        max: usize,
    },
    /// The last character is not a shape symbol (`found` is it, or empty where it is a figure).
    NotAShape {
        found: String,
    },
    /// A character that is neither a figure nor a space.
    NotAFigure {
        found: String,
    },
    NoSomersault,
    TooManyQuarters {
        quarters: u32,
        max: u32,
    },
    /// `quarters` need `least` (or, with a partial last somersault, `most`) figures; `found` were written.
    FigureCount {
        quarters: u32,
        least: usize,
        most: usize,
        found: usize,
    },
}

impl std::fmt::Display for NotationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use NotationError::*;
        match self {
            Empty => write!(f, "the notation is empty: write quarter somersaults, twists, shape, e.g. 4 2 /"),
            TooLong { chars, max } => write!(f, "the notation has {chars} characters, more than the {max} allowed"),
            NotAShape { found } if found.is_empty() => {
                write!(f, "the shape is missing at the end: use o (tuck), < (pike) or / (straight)")
            }
            NotAShape { found } => write!(f, "{found} is not a shape: use o, < or /"),
            NotAFigure { found } => write!(f, "{found} is not a twist figure: use a digit, or - for none"),
            NoSomersault => write!(f, "a skill needs at least one quarter somersault"),
            TooManyQuarters { quarters, max } => {
                write!(f, "{quarters} quarter somersaults is more than the {max} a skill may have")
            }
            FigureCount { quarters, least, most, found } => {
                let need = if least == most { format!("{least}") } else { format!("{least} or {most}") };
                let s = if *found == 1 { "" } else { "s" };
                write!(f, "{quarters} quarter somersaults need {need} twist figures (one per somersault), got {found} figure{s}")
            }
        }
    }
}

impl Skill {
    /// Reads a notation; spaces are optional where the reading is unambiguous.
    pub fn parse(text: &str) -> Result<Skill, NotationError> {
        let text = text.trim();
        let chars = text.chars().count();
        if chars == 0 {
            return Err(NotationError::Empty);
        }
        if chars > MAX_NOTATION_CHARS {
            return Err(NotationError::TooLong { chars, max: MAX_NOTATION_CHARS });
        }
        let last = text.chars().last().expect("not empty");
        let shape = Shape::from_symbol(last).ok_or_else(|| NotationError::NotAShape {
            found: if is_figure(last) { String::new() } else { last.to_string() },
        })?;
        let body = &text[..text.len() - last.len_utf8()];
        if let Some(c) = body.chars().find(|&c| !is_figure(c) && !c.is_whitespace()) {
            return Err(NotationError::NotAFigure { found: c.to_string() });
        }
        let tokens: Vec<&str> = body.split_whitespace().collect();
        let Some(first) = tokens.first() else { return Err(NotationError::NoSomersault) };
        // Spaced: the first number is the quarters, every character after it a figure. Otherwise the quarters are
        // the first one or two digits, whichever leaves a figure count that fits. Both never fit: two digits within
        // the limit start with 1, and one quarter somersault takes one figure, which two digits would leave none.
        if tokens.len() > 1 && first.len() <= 2 && first.chars().all(|c| c.is_ascii_digit()) {
            let figures: String = tokens[1..].concat();
            return Self::from_parts(first, &figures, shape);
        }
        let joined: String = tokens.concat();
        let one = Self::from_parts(&joined[..1], &joined[1..], shape);
        let two = (joined.len() > 1).then(|| Self::from_parts(&joined[..2], &joined[2..], shape));
        match (one, two) {
            (Ok(s), _) | (_, Some(Ok(s))) => Ok(s),
            // The error of the reading a writer more likely meant: two digits where they are within the limit.
            (_, Some(Err(e)))
                if !matches!(e, NotationError::TooManyQuarters { .. } | NotationError::NotAFigure { .. }) =>
            {
                Err(e)
            }
            (Err(e), _) => Err(e),
        }
    }

    fn from_parts(quarters: &str, figures: &str, shape: Shape) -> Result<Skill, NotationError> {
        let quarters: u32 = match quarters.parse() {
            Ok(q) if q > 0 => q,
            // Zero, or a `-` where the quarters go.
            _ => return Err(NotationError::NoSomersault),
        };
        if quarters > MAX_SKILL_QUARTERS {
            return Err(NotationError::TooManyQuarters { quarters, max: MAX_SKILL_QUARTERS });
        }
        let half_twists: Vec<u32> = figures.chars().map(|c| c.to_digit(10).unwrap_or(0)).collect();
        let (least, most) = figure_counts(quarters);
        if !(least..=most).contains(&half_twists.len()) {
            return Err(NotationError::FigureCount { quarters, least, most, found: half_twists.len() });
        }
        Ok(Skill { quarters, half_twists, shape })
    }

    /// The notation written out: numbers apart, `-` for no twist where there is one figure, `0` among several.
    pub fn notation(&self) -> String {
        let lone = self.half_twists.len() == 1;
        let figures = self.half_twists.iter().map(|&h| if h == 0 && lone { "-".into() } else { h.to_string() });
        std::iter::once(self.quarters.to_string())
            .chain(figures)
            .chain(std::iter::once(self.shape.symbol().to_string()))
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// Half twists in all.
    pub fn total_half_twists(&self) -> u32 {
        self.half_twists.iter().sum()
    }

    /// Whole somersaults completed.
    pub fn completed_somersaults(&self) -> u32 {
        self.quarters / 4
    }

    /// The somersaults' turns (a quarter somersault is 0.25).
    pub fn turns(&self) -> f64 {
        f64::from(self.quarters) / 4.0
    }
}

fn is_figure(c: char) -> bool {
    c.is_ascii_digit() || c == '-'
}

/// How many figures a skill of `quarters` has: one per whole somersault (at least one), and one more where a last
/// partial somersault has its own.
fn figure_counts(quarters: u32) -> (usize, usize) {
    let whole = (quarters / 4).max(1) as usize;
    let started = quarters.div_ceil(4) as usize;
    (whole, started.max(whole))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn skill(q: u32, h: &[u32], shape: Shape) -> Skill {
        Skill { quarters: q, half_twists: h.to_vec(), shape }
    }

    #[test]
    fn notations_read_with_or_without_spaces() {
        use Shape::*;
        for (text, expected) in [
            ("4 2 /", skill(4, &[2], Straight)),
            ("42/", skill(4, &[2], Straight)),
            ("4 - o", skill(4, &[0], Tuck)),
            ("8 1 1 <", skill(8, &[1, 1], Pike)),
            ("811<", skill(8, &[1, 1], Pike)),
            ("811 <", skill(8, &[1, 1], Pike)),
            ("8 0 0 o", skill(8, &[0, 0], Tuck)),
            ("12 0 0 1 o", skill(12, &[0, 0, 1], Tuck)),
            ("12001o", skill(12, &[0, 0, 1], Tuck)),
            ("3 - <", skill(3, &[0], Pike)),
            ("5 1 o", skill(5, &[1], Tuck)),
            ("5 0 1 o", skill(5, &[0, 1], Tuck)),
            ("11 0 0 <", skill(11, &[0, 0], Pike)),
            ("  4 3 /  ", skill(4, &[3], Straight)),
        ] {
            assert_eq!(Skill::parse(text), Ok(expected.clone()), "{text}");
            assert_eq!(Skill::parse(&expected.notation()), Ok(expected), "{text} written out");
        }
        assert_eq!(skill(4, &[0], Pike).notation(), "4 - <");
        assert_eq!(skill(8, &[0, 2], Tuck).notation(), "8 0 2 o");
    }

    #[test]
    fn bad_notation_names_its_bad_part() {
        use NotationError::*;
        let err = |t: &str| Skill::parse(t).unwrap_err();
        assert_eq!(err(""), Empty);
        assert_eq!(err("4 2 x"), NotAShape { found: "x".into() });
        assert_eq!(err("4 2 x").to_string(), "x is not a shape: use o, < or /");
        assert_eq!(err("4 2"), NotAShape { found: String::new() });
        assert_eq!(err("4 a /"), NotAFigure { found: "a".into() });
        assert_eq!(err("0 - /"), NoSomersault);
        assert_eq!(err("/"), NoSomersault);
        assert_eq!(err("8 1 /"), FigureCount { quarters: 8, least: 2, most: 2, found: 1 });
        assert_eq!(err("4 1 1 1 /"), FigureCount { quarters: 4, least: 1, most: 1, found: 3 });
        assert_eq!(err("40 0 0 0 0 0 0 0 0 0 0 /"), TooManyQuarters { quarters: 40, max: MAX_SKILL_QUARTERS });
        assert!(matches!(err(&"4 ".repeat(40)), TooLong { .. }));
        // "1 2 1" would need 1 quarter with three figures, "12 1" three figures: neither reads.
        assert!(matches!(err("121/"), FigureCount { .. }), "{:?}", err("121/"));
    }

    #[test]
    fn digits_without_spaces_read_the_one_way_that_fits() {
        // 51 quarters are past the limit: 5 quarters with two figures. One quarter takes one figure: 16 with four.
        assert_eq!(Skill::parse("511o"), Ok(skill(5, &[1, 1], Shape::Tuck)));
        assert_eq!(Skill::parse("160000/"), Ok(skill(16, &[0, 0, 0, 0], Shape::Straight)));
        // Neither fits: the error of the two-digit reading, where its quarters are within the limit.
        assert_eq!(Skill::parse("161/"), Err(NotationError::FigureCount { quarters: 16, least: 4, most: 4, found: 1 }));
        assert_eq!(Skill::parse("81/"), Err(NotationError::FigureCount { quarters: 8, least: 2, most: 2, found: 1 }));
    }
}
