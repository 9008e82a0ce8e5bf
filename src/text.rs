//! How a user's text and numbers are put into messages: text with its control characters escaped (a move's name
//! holding an escape sequence must not retitle or clear the terminal it is printed on), and numbers short (an angle
//! of 1e300 is not printed with 300 digits).

use std::borrow::Cow;
use std::fmt::Write;

/// `s` with every control character written as a `\u{..}` escape; `s` itself where it has none.
pub fn printable(s: &str) -> Cow<'_, str> {
    if !s.chars().any(char::is_control) {
        return Cow::Borrowed(s);
    }
    let mut out = String::with_capacity(s.len() + 8);
    for ch in s.chars() {
        if ch.is_control() {
            let _ = write!(out, "\\u{{{:x}}}", ch as u32);
        } else {
            out.push(ch);
        }
    }
    Cow::Owned(out)
}

/// `text` without the byte-order mark some editors put first (U+FEFF): it is no part of a file's content, and a
/// parser that met it would refuse the file with an invisible character in its message.
pub fn without_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// Magnitudes from which [`short`] writes a number in exponent form.
const EXPONENT_FROM: f64 = 1e6;

/// `x` as the shortest text that reads back as it, in exponent form when it is huge or tiny.
pub fn short(x: f64) -> String {
    let size = x.abs();
    if x.is_finite() && x != 0.0 && !(1e-4..EXPONENT_FROM).contains(&size) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_are_escaped_and_the_rest_kept() {
        assert_eq!(printable("M1 back tuck, 后空翻"), "M1 back tuck, 后空翻");
        assert_eq!(printable("a\u{1b}]0;owned\u{7}b\u{1b}[2J\n"), "a\\u{1b}]0;owned\\u{7}b\\u{1b}[2J\\u{a}");
        assert!(!printable("\u{9b}31m").chars().any(char::is_control), "C1 controls too");
    }

    #[test]
    fn a_byte_order_mark_is_dropped_and_only_at_the_start() {
        assert_eq!(without_bom("\u{feff}HIERARCHY"), "HIERARCHY");
        assert_eq!(without_bom("a\u{feff}"), "a\u{feff}");
    }

    #[test]
    fn numbers_stay_short_and_read_back() {
        for (x, text) in [(1e300, "1e300"), (-2.5e7, "-2.5e7"), (720.5, "720.5"), (0.0, "0"), (3e-9, "3e-9")] {
            assert_eq!(short(x), text);
            assert_eq!(short(x).parse::<f64>().unwrap(), x);
        }
        assert_eq!(short(f64::NAN), "NaN");
    }
}
