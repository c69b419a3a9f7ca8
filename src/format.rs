//! How numbers, vectors and quaternions are written for people: fixed precision, `-0` folded
//! to `0`, quaternions always labelled scalar first.

use glam::{DQuat, DVec3};

/// Decimals in `values` output and snapshots.
pub const DECIMALS: usize = 9;

/// Decimals at most in narration, where a student reads the numbers.
pub const SHORT_DECIMALS: usize = 6;

/// `x` with [`DECIMALS`] decimals; a value that rounds to zero is written `0.000000000`, never
/// with a minus sign, so that snapshots do not flicker between `-0` and `0`.
#[must_use]
pub fn fixed(x: f64) -> String {
    fold_negative_zero(format!("{x:.DECIMALS$}"))
}

/// `x` as [`fixed`] writes it, but a small one, which fixed decimals would round away, in
/// scientific notation with nine significant digits: `3e-9`, `1.25e-12`. For a failed check,
/// whose two sides must read differently.
#[must_use]
pub fn precise(x: f64) -> String {
    if x != 0.0 && x.abs() < 1e-3 {
        let text = format!("{x:.8e}");
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        let mantissa =
            if mantissa.contains('.') { mantissa.trim_end_matches('0').trim_end_matches('.') } else { mantissa };
        format!("{mantissa}e{exponent}")
    } else {
        fixed(x)
    }
}

/// `x` with enough digits to show a difference of `difference` in it: fixed decimals, as
/// [`fixed`] writes, but more of them where the difference is finer than they show (up to 17),
/// and a small `x` in scientific notation with as many significant digits. For a failed check,
/// whose sides, 6.1e−12 apart, must not read as the same number.
#[must_use]
pub fn showing(x: f64, difference: f64) -> String {
    let finer = if difference > 0.0 && difference.is_finite() { (-difference.log10()).ceil() as i32 + 1 } else { 0 };
    // Small, but not so small that it is rounding beside the difference: `2.2e-16` next to a
    // difference of 1 is a zero.
    if x != 0.0 && x.abs() < 1e-3 && x.abs() >= difference / 10.0 {
        let significant = (x.abs().log10().floor() as i32 + finer).clamp(8, 16);
        let text = format!("{x:.*e}", usize::try_from(significant).unwrap_or(8));
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        let mantissa =
            if mantissa.contains('.') { mantissa.trim_end_matches('0').trim_end_matches('.') } else { mantissa };
        return format!("{mantissa}e{exponent}");
    }
    let decimals = usize::try_from(finer.clamp(DECIMALS as i32, 17)).unwrap_or(DECIMALS);
    fold_negative_zero(format!("{x:.decimals$}"))
}

/// `x` with at most [`SHORT_DECIMALS`] decimals and no trailing zeros: `0.707107`, `0.5`, `1`.
#[must_use]
pub fn short(x: f64) -> String {
    let text = format!("{x:.SHORT_DECIMALS$}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    fold_negative_zero(text.to_owned())
}

/// Like [`short`], with the minus sign a reader sees, `−`: for narration and messages.
#[must_use]
pub fn signed(x: f64) -> String {
    short(x).replace('-', "−")
}

/// A number for a student to read: like [`short`], but a small error such as `1.4e-7` is written
/// in scientific notation rather than rounded to `0`; below 1e-12 it is rounding noise, `0`.
#[must_use]
pub fn readable(x: f64) -> String {
    if x.abs() < 1e-12 {
        "0".into()
    } else if x.abs() < 1e-4 {
        format!("{x:.1e}").replace(".0e", "e").replace('-', "−")
    } else {
        short(x)
    }
}

/// A matrix row under row, its columns aligned on the right: a Markdown code block, which a
/// viewer, a page and a terminal all show as it is written.
#[must_use]
pub fn matrix_rows(rows: &[Vec<f64>]) -> String {
    let cells: Vec<Vec<String>> =
        rows.iter().map(|row| row.iter().map(|&x| readable(x).replace('-', "−")).collect()).collect();
    let width = cells.iter().flatten().map(|c| c.chars().count()).max().unwrap_or(1);
    let rows: Vec<String> =
        cells.iter().map(|row| row.iter().map(|c| format!("{c:>width$}")).collect::<Vec<_>>().join("   ")).collect();
    format!("```text\n{}\n```", rows.join("\n"))
}

/// A lesson's expression as a student reads it: `√2/2` for `sqrt(2)/2`, `√(a + b)` for
/// `sqrt(a + b)`, `π` for `pi`, `90°` for `90deg`, `a · b` for `a * b`, `−` for a minus sign.
/// Only the notation changes, never the order of what is written.
#[must_use]
pub fn written(expression: &str) -> String {
    let mut out = String::with_capacity(expression.len());
    let mut rest = expression;
    while !rest.is_empty() {
        let word_end = rest.find(|c: char| !(c.is_alphanumeric() || c == '_' || c == '.')).unwrap_or(rest.len());
        let (word, after) = rest.split_at(word_end.max(rest.chars().next().map_or(1, char::len_utf8)));
        let previous_is_word = out.chars().last().is_some_and(|c| c.is_alphanumeric() || c == '_');
        match word {
            "sqrt" if after.starts_with('(') => {
                // `sqrt(2)` → `√2`; anything longer keeps its parentheses.
                let Some(close) = matching_paren(after) else {
                    out.push('√');
                    rest = after;
                    continue;
                };
                let inside = &after[1..close];
                if inside.chars().all(|c| c.is_ascii_digit() || c == '.') {
                    out.push('√');
                    out.push_str(inside);
                } else {
                    out.push_str("√(");
                    out.push_str(&written(inside));
                    out.push(')');
                }
                rest = &after[close + 1..];
                continue;
            }
            "pi" if !previous_is_word => out.push('π'),
            "*" => out.push('·'),
            "-" => out.push('−'),
            w if w.ends_with("deg") && w[..w.len() - 3].parse::<f64>().is_ok() => {
                out.push_str(&w[..w.len() - 3]);
                out.push('°');
            }
            w => out.push_str(w),
        }
        rest = after;
    }
    out
}

/// The index of the `)` that closes the `(` at the start of `text`, if there is one.
fn matching_paren(text: &str) -> Option<usize> {
    let mut depth = 0;
    for (i, c) in text.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 {
                    return Some(i);
                }
            }
            _ => {}
        }
    }
    None
}

/// A size or a tolerance, readably: `0.25`, `3`, `1e-9`, `2.2e-16`.
#[must_use]
pub fn magnitude(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        short(x)
    } else {
        let text = format!("{x:.1e}");
        text.replace(".0e", "e")
    }
}

/// `1 step`, `2 steps`: a count with its noun, singular or plural as it needs.
#[must_use]
pub fn count(n: usize, singular: &str, plural: &str) -> String {
    format!("{n} {}", noun(n, singular, plural))
}

/// The noun for `n` things: `singular` for one, `plural` otherwise.
#[must_use]
pub fn noun<'a>(n: usize, singular: &'a str, plural: &'a str) -> &'a str {
    if n == 1 { singular } else { plural }
}

/// Words as code, in backticks, between `separator`s: "`a`, `b`".
#[must_use]
pub fn ticked<S: AsRef<str>>(words: impl IntoIterator<Item = S>, separator: &str) -> String {
    words.into_iter().map(|w| format!("`{}`", w.as_ref())).collect::<Vec<_>>().join(separator)
}

fn fold_negative_zero(text: String) -> String {
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_owned(),
        _ => text,
    }
}

/// `(w, x, y, z)` with each component written by `number`.
#[must_use]
pub fn quat_with(q: DQuat, number: impl Fn(f64) -> String) -> String {
    format!("({}, {}, {}, {})", number(q.w), number(q.x), number(q.y), number(q.z))
}

/// `(x, y, z)` with each component written by `number`.
#[must_use]
pub fn vec3_with(v: DVec3, number: impl Fn(f64) -> String) -> String {
    format!("({}, {}, {})", number(v.x), number(v.y), number(v.z))
}

/// Numbers in parentheses, each written by `number`: a matrix's row.
#[must_use]
pub fn tuple_with(values: &[f64], number: impl Fn(f64) -> String) -> String {
    format!("({})", values.iter().map(|&x| number(x)).collect::<Vec<_>>().join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expressions_are_written_as_a_student_reads_them() {
        assert_eq!(written("sqrt(2)/2"), "√2/2");
        assert_eq!(written("2 sqrt(a + b*c)"), "2 √(a + b·c)");
        assert_eq!(written("angle(r, x) = 90deg"), "angle(r, x) = 90°");
        assert_eq!(written("q(x, pi/2 rad) * v - 1"), "q(x, π/2 rad) · v − 1");
        assert_eq!(written("pipe - spin_pi"), "pipe − spin_pi");
        assert_eq!(written("sqrt("), "√(");
    }

    #[test]
    fn negative_zero_is_folded() {
        assert_eq!(fixed(-0.0), "0.000000000");
        assert_eq!(fixed(-1e-12), "0.000000000");
        assert_eq!(fixed(-0.5), "-0.500000000");
        assert_eq!(short(-1e-12), "0");
        assert_eq!(short(-0.5), "-0.5");
    }

    #[test]
    fn short_numbers_drop_trailing_zeros() {
        assert_eq!(short(std::f64::consts::FRAC_1_SQRT_2), "0.707107");
        assert_eq!(short(1.0), "1");
        assert_eq!(short(10.0), "10");
    }

    #[test]
    fn readable_numbers_keep_small_errors() {
        assert_eq!(readable(1.4e-7), "1.4e−7");
        assert_eq!(readable(-2.0e-16), "0");
        assert_eq!(readable(0.25), "0.25");
    }

    #[test]
    fn magnitudes() {
        assert_eq!(magnitude(1.0), "1");
        assert_eq!(magnitude(0.25), "0.25");
        assert_eq!(magnitude(1e-9), "1e-9");
        assert_eq!(magnitude(2.2e-16), "2.2e-16");
    }

    #[test]
    fn counts_take_the_right_noun() {
        assert_eq!(count(1, "step", "steps"), "1 step");
        assert_eq!(count(0, "step", "steps"), "0 steps");
        assert_eq!(count(2, "check holds", "checks hold"), "2 checks hold");
        assert_eq!(ticked(["a", "b"], ", "), "`a`, `b`");
        assert_eq!(ticked(Vec::<String>::new(), ", "), "");
    }

    #[test]
    fn quaternions_are_scalar_first() {
        assert_eq!(quat_with(DQuat::from_xyzw(1.0, 2.0, 3.0, 4.0), short), "(4, 1, 2, 3)");
    }
}

/// How a placeholder writes the numbers of its value, after a `:`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NumberFormat {
    /// `:eN`: scientific notation, N digits after the point: `3.850e−16`.
    Scientific(u8),
    /// `:fN`: N digits after the point, however small: `0.000001`.
    Fixed(u8),
}

impl NumberFormat {
    /// The most digits a format may ask for.
    pub const MAX_DIGITS: u8 = 17;

    /// The format written `text` (`e3`, `f9`), if it is one.
    #[must_use]
    pub fn parse(text: &str) -> Option<Self> {
        let (kind, digits) = text.split_at_checked(1)?;
        let digits: u8 = digits.parse().ok().filter(|d| *d <= Self::MAX_DIGITS && !digits.starts_with('+'))?;
        match kind {
            "e" => Some(Self::Scientific(digits)),
            "f" => Some(Self::Fixed(digits)),
            _ => None,
        }
    }

    /// `x` in this format, with the minus sign a reader sees.
    #[must_use]
    pub fn write(self, x: f64) -> String {
        let text = match self {
            Self::Scientific(d) => format!("{x:.*e}", usize::from(d)),
            Self::Fixed(d) => format!("{x:.*}", usize::from(d)),
        };
        text.replace('-', "−")
    }
}
