//! Tables of samples a lesson reads, such as a real IMU's log: a CSV file with a header row, read
//! with the `csv` crate, its columns named and given units by the lesson.
//!
//! A table is read whole and checked before anything uses it: every cell a number, finite, the
//! time strictly increasing, each column's unit the one its header names. Whatever is wrong is
//! one [`DataError`], naming the file, line and column, and nothing of the table is kept.

use std::io::{BufRead, Read};
use std::path::{Path, PathBuf};

use crate::limits::MAX_DATA_BYTES;
use crate::value::Series;

/// The unit a column's numbers are in, as a lesson writes it after `in`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// `s`.
    Seconds,
    /// `ms`.
    Milliseconds,
    /// `deg/s`.
    DegreesPerSecond,
    /// `rad/s`.
    RadiansPerSecond,
    /// `g`, the standard gravity.
    G,
    /// `m/s^2`.
    MetresPerSecondSquared,
}

/// What a unit measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// A time, kept in seconds.
    Time,
    /// An angular velocity, kept in radians per second.
    AngularVelocity,
    /// An acceleration, kept in g.
    Acceleration,
}

/// The standard gravity, in m/s².
const STANDARD_GRAVITY: f64 = 9.806_65;

impl Unit {
    /// Every unit, as written.
    pub const ALL: [(&'static str, Unit); 6] = [
        ("s", Unit::Seconds),
        ("ms", Unit::Milliseconds),
        ("deg/s", Unit::DegreesPerSecond),
        ("rad/s", Unit::RadiansPerSecond),
        ("g", Unit::G),
        ("m/s^2", Unit::MetresPerSecondSquared),
    ];

    /// The unit written `text`, in a lesson or in a header's parentheses (`°/s`, `m/s²` too).
    #[must_use]
    pub fn parse(text: &str) -> Option<Unit> {
        let text = text.trim().replace('°', "deg").replace('²', "^2");
        let text = match text.as_str() {
            "dps" | "degrees/s" => "deg/s",
            "m/s2" => "m/s^2",
            "sec" => "s",
            other => other,
        };
        Self::ALL.iter().find(|(written, _)| written.eq_ignore_ascii_case(text)).map(|(_, unit)| *unit)
    }

    /// How the lesson writes it.
    #[must_use]
    pub fn text(self) -> &'static str {
        Self::ALL.iter().find(|(_, unit)| *unit == self).map_or("", |(text, _)| text)
    }

    /// What it measures.
    #[must_use]
    pub fn quantity(self) -> Quantity {
        match self {
            Self::Seconds | Self::Milliseconds => Quantity::Time,
            Self::DegreesPerSecond | Self::RadiansPerSecond => Quantity::AngularVelocity,
            Self::G | Self::MetresPerSecondSquared => Quantity::Acceleration,
        }
    }

    /// A number in this unit, in the one its quantity is kept in: seconds, rad/s or g.
    #[must_use]
    pub fn standard(self, x: f64) -> f64 {
        match self {
            Self::Seconds | Self::RadiansPerSecond | Self::G => x,
            Self::Milliseconds => x / 1000.0,
            Self::DegreesPerSecond => x.to_radians(),
            Self::MetresPerSecondSquared => x / STANDARD_GRAVITY,
        }
    }
}

/// A column the lesson asks for: `gyro = columns 2 to 4 in deg/s`.
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnSpec {
    /// Its name in the lesson.
    pub name: String,
    /// The first of its columns in the file, from 1.
    pub first: usize,
    /// How many: 1 for a number, 3 for a vector.
    pub width: usize,
    /// Their unit.
    pub unit: Unit,
}

/// A table read and checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The file, as the lesson names it.
    pub file: String,
    /// How many rows of samples (the header not counted).
    pub rows: usize,
    /// How many bytes of the file were read.
    pub bytes: u64,
    /// The columns asked for, with their cells row by row (`width` a row), as the file writes
    /// them: [`Table::number`] gives them in the unit their quantity is kept in.
    pub columns: Vec<(ColumnSpec, Cells)>,
}

impl Table {
    /// The column named `name`.
    #[must_use]
    pub fn column(&self, name: &str) -> Option<&(ColumnSpec, Cells)> {
        self.columns.iter().find(|(spec, _)| spec.name == name)
    }

    /// Number `i` of a column's row `k` (from 0), in the unit its quantity is kept in.
    #[must_use]
    pub fn number(&self, column: usize, k: usize, i: usize) -> f64 {
        let (spec, cells) = &self.columns[column];
        spec.unit.standard(cells.get(k * spec.width + i))
    }

    /// A column's row `k` (from 0): a number, or the three of a vector.
    #[must_use]
    pub fn sample(&self, column: usize, k: usize) -> Sample {
        match self.columns[column].0.width {
            1 => Sample::Number(self.number(column, k, 0)),
            _ => Sample::Vector(self.vector(column, k)),
        }
    }

    /// A column of vectors' row `k`.
    #[must_use]
    pub fn vector(&self, column: usize, k: usize) -> glam::DVec3 {
        let (spec, cells) = &self.columns[column];
        let [x, y, z] = cells.three(k * spec.width);
        glam::DVec3::new(spec.unit.standard(x), spec.unit.standard(y), spec.unit.standard(z))
    }

    /// A column summed up for `count`, `max`, `min` and `mean`: its numbers, or the lengths of
    /// its vectors; angular velocities are angles (a second).
    #[must_use]
    pub fn summary(&self, column: usize) -> Option<Series> {
        let spec = &self.columns[column].0;
        let angles = spec.unit.quantity() == Quantity::AngularVelocity;
        let length = |k: usize| (0..spec.width).map(|i| self.number(column, k, i).powi(2)).sum::<f64>().sqrt();
        Series::of((0..self.rows).map(length), angles)
    }
}

/// One row of a column.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Sample {
    /// A column of numbers'.
    Number(f64),
    /// A column of vectors'.
    Vector(glam::DVec3),
}

/// A column's cells, each the number its text is, kept in 5 bytes rather than 8 where the text
/// allows: a log of a million rows is tens of megabytes of numbers.
///
/// A cell written as a decimal of at most 9 significant digits, `−12.345678` or `1.5e-3`, is
/// kept as its digits `m` and its power of ten `e`. The number is `m / 10⁻ᵉ` (or `m · 10ᵉ`),
/// which is exactly the `f64` its text parses to: `m` and `10^|e|` are exact in an `f64`
/// (`|m| < 2³¹`, `|e| ≤ 22`), and one division or product is rounded correctly, as the parse
/// is. `-0`, a number of its own in an `f64`, is kept as `m = 0` with the power
/// [`NEGATIVE_ZERO`]. A column with any other cell (more digits, exponents past 22) keeps
/// `f64`s.
#[derive(Debug, Clone, PartialEq)]
pub enum Cells {
    /// Digits and powers of ten, cell by cell.
    Decimal {
        /// Each cell's digits, `m`.
        digits: Vec<i32>,
        /// Each cell's power of ten, `e`.
        powers: Vec<i8>,
    },
    /// The numbers.
    Float(Vec<f64>),
}

/// The powers of ten exact in an `f64`: `10^0` to `10^22`.
const EXACT_POWERS: usize = 23;

/// The power that marks a cell of digits `0` as `-0`.
const NEGATIVE_ZERO: i8 = i8::MIN;

impl Cells {
    fn new() -> Self {
        Self::Decimal { digits: Vec::new(), powers: Vec::new() }
    }

    /// Cell `i`'s number.
    #[must_use]
    pub fn get(&self, i: usize) -> f64 {
        match self {
            Self::Decimal { digits, powers } => decimal_value(digits[i], powers[i]),
            Self::Float(numbers) => numbers[i],
        }
    }

    /// Gives back what its vectors hold beyond its cells.
    fn shrink_to_fit(&mut self) {
        match self {
            Self::Decimal { digits, powers } => {
                digits.shrink_to_fit();
                powers.shrink_to_fit();
            }
            Self::Float(numbers) => numbers.shrink_to_fit(),
        }
    }

    /// Cells `i`, `i + 1` and `i + 2`'s numbers: a vector's.
    fn three(&self, i: usize) -> [f64; 3] {
        match self {
            Self::Decimal { digits, powers } => {
                let (digits, powers) = (&digits[i..i + 3], &powers[i..i + 3]);
                [0, 1, 2].map(|n| decimal_value(digits[n], powers[n]))
            }
            Self::Float(numbers) => [numbers[i], numbers[i + 1], numbers[i + 2]],
        }
    }

    /// How many cells.
    #[must_use]
    pub fn len(&self) -> usize {
        match self {
            Self::Decimal { digits, .. } => digits.len(),
            Self::Float(numbers) => numbers.len(),
        }
    }

    /// Whether it has none.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Adds a cell whose text is `text`, returning its number; `None`, and nothing added, if it
    /// is not a finite number.
    fn push(&mut self, text: &str) -> Option<f64> {
        if let Self::Decimal { digits, powers } = self {
            if let Some((m, e)) = decimal(text) {
                digits.push(m);
                powers.push(e);
                return Some(decimal_value(m, e));
            }
            let x = parse(text)?;
            let mut numbers: Vec<f64> = (0..digits.len()).map(|i| decimal_value(digits[i], powers[i])).collect();
            numbers.push(x);
            *self = Self::Float(numbers);
            return Some(x);
        }
        let x = parse(text)?;
        if let Self::Float(numbers) = self {
            numbers.push(x);
        }
        Some(x)
    }
}

/// A cell's number, if it is a finite one.
fn parse(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|x| x.is_finite())
}

/// `m · 10ᵉ`, rounded once.
#[inline]
fn decimal_value(m: i32, e: i8) -> f64 {
    const POWERS: [f64; EXACT_POWERS] = {
        let mut powers = [1.0; EXACT_POWERS];
        let mut k = 1;
        while k < EXACT_POWERS {
            powers[k] = powers[k - 1] * 10.0;
            k += 1;
        }
        powers
    };
    if e == NEGATIVE_ZERO {
        return -0.0;
    }
    let power = POWERS[usize::from(e.unsigned_abs())];
    if e < 0 { f64::from(m) / power } else { f64::from(m) * power }
}

/// A cell's text as `(m, e)` with `m · 10ᵉ` its number ([`Cells`]), if it is a decimal that
/// fits: an optional sign, digits with an optional point among them, an optional exponent. One
/// pass over the bytes: a log has millions of cells.
fn decimal(text: &str) -> Option<(i32, i8)> {
    let bytes = text.trim().as_bytes();
    let (negative, mut at) = match bytes.first()? {
        b'-' => (true, 1),
        b'+' => (false, 1),
        _ => (false, 0),
    };
    let (mut m, mut digits, mut fraction, mut point) = (0_i64, 0_usize, 0_i32, false);
    while let Some(&byte) = bytes.get(at) {
        match byte {
            b'0'..=b'9' => {
                m = m * 10 + i64::from(byte - b'0');
                if m > i64::from(i32::MAX) {
                    return None;
                }
                digits += 1;
                fraction += i32::from(point);
            }
            b'.' if !point => point = true,
            b'e' | b'E' => break,
            _ => return None,
        }
        at += 1;
    }
    if digits == 0 {
        return None;
    }
    let exponent = match bytes.get(at) {
        None => 0,
        Some(_) => std::str::from_utf8(&bytes[at + 1..]).ok()?.parse::<i32>().ok()?,
    };
    if m == 0 {
        return Some((0, if negative { NEGATIVE_ZERO } else { 0 }));
    }
    let e =
        i8::try_from(exponent.checked_sub(fraction)?).ok().filter(|e| usize::from(e.unsigned_abs()) < EXACT_POWERS)?;
    let m = i32::try_from(if negative { -m } else { m }).ok()?;
    Some((m, e))
}

/// What is wrong with a table.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DataError {
    /// The file cannot be opened or read.
    #[error("{file}: cannot be read: {reason}")]
    Unreadable {
        /// The file.
        file: String,
        /// Why.
        reason: String,
    },
    /// A path that leaves the lesson's folder.
    #[error("{file} is outside the lesson's folder: a lesson reads only the files beside it or below")]
    Outside {
        /// The file.
        file: String,
    },
    /// Past [`MAX_DATA_BYTES`].
    #[error("{file} has more than {max} bytes, the most a table may have")]
    TooLarge {
        /// The file.
        file: String,
        /// The limit.
        max: u64,
    },
    /// No header, or no rows under it.
    #[error("{file}: {what}")]
    Empty {
        /// The file.
        file: String,
        /// What is missing.
        what: &'static str,
    },
    /// A column past the header's last.
    #[error("{file}:1: the header has {columns} columns, so there is no column {asked} for `{name}`")]
    NoColumn {
        /// The file.
        file: String,
        /// How many the header has.
        columns: usize,
        /// The column asked for.
        asked: usize,
        /// The lesson's name for it.
        name: String,
    },
    /// A header whose unit is not the lesson's.
    #[error("{file}:1:{column}: the header says `{header}`, but the lesson reads this column in {unit}")]
    HeaderUnit {
        /// The file.
        file: String,
        /// The column, from 1.
        column: usize,
        /// The header's cell.
        header: String,
        /// The lesson's unit.
        unit: &'static str,
    },
    /// A first row of numbers, where the header should be.
    #[error("{file}:1: the first row is numbers, not a header naming the columns")]
    NoHeader {
        /// The file.
        file: String,
    },
    /// A row with more or fewer fields than the header.
    #[error("{file}:{line}: this row has {found} fields, the header {expected}")]
    RowLength {
        /// The file.
        file: String,
        /// The line.
        line: u64,
        /// How many the header has.
        expected: usize,
        /// How many this row has.
        found: usize,
    },
    /// A cell that is not a finite number.
    #[error("{file}:{line}:{column}: `{cell}` is not a finite number")]
    NotNumber {
        /// The file.
        file: String,
        /// The line.
        line: u64,
        /// The column, from 1.
        column: usize,
        /// The cell.
        cell: String,
    },
    /// Time that does not move on.
    #[error("{file}:{line}:{column}: the time {now} s does not come after the row before's {before} s")]
    TimeBackwards {
        /// The file.
        file: String,
        /// The line.
        line: u64,
        /// The time column, from 1.
        column: usize,
        /// The row before's time.
        before: f64,
        /// This row's.
        now: f64,
    },
    /// A line the CSV reader cannot read (a quote left open, bytes that are not UTF-8).
    #[error("{file}:{line}: {reason}")]
    Malformed {
        /// The file.
        file: String,
        /// The line.
        line: u64,
        /// Why.
        reason: String,
    },
}

/// Where the lesson's `data … from FILE` points: FILE relative to the lesson's folder, which it
/// must stay inside, links followed.
///
/// # Errors
///
/// If it cannot be found, or leaves the folder.
pub fn locate(lesson: &Path, file: &str) -> Result<PathBuf, DataError> {
    let folder = lesson.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let unreadable = |e: std::io::Error| DataError::Unreadable { file: file.to_owned(), reason: e.to_string() };
    let folder = folder.canonicalize().map_err(unreadable)?;
    let path = folder.join(file).canonicalize().map_err(unreadable)?;
    if !path.starts_with(&folder) {
        return Err(DataError::Outside { file: file.to_owned() });
    }
    Ok(path)
}

/// Reads and checks the table at `path` (named `file` in messages), keeping `columns`. A column
/// of times must increase from row to row.
///
/// # Errors
///
/// The first thing wrong, with its place.
pub fn read(path: &Path, file: &str, columns: &[ColumnSpec]) -> Result<Table, DataError> {
    let unreadable = |e: std::io::Error| DataError::Unreadable { file: file.to_owned(), reason: e.to_string() };
    // Before opening: opening a pipe would wait for a writer, and a device may never end.
    let metadata = std::fs::metadata(path).map_err(unreadable)?;
    if !metadata.is_file() {
        let reason = "not a regular file".to_owned();
        return Err(DataError::Unreadable { file: file.to_owned(), reason });
    }
    let opened = std::fs::File::open(path).map_err(unreadable)?;
    if metadata.len() > MAX_DATA_BYTES {
        return Err(DataError::TooLarge { file: file.to_owned(), max: MAX_DATA_BYTES });
    }
    // Read as a stream, so that memory holds the numbers kept and not the text; the limit holds
    // while reading too, as the file may grow.
    let counted = std::rc::Rc::new(std::cell::Cell::new(0_u64));
    let mut input = std::io::BufReader::with_capacity(
        1 << 16,
        Counted { inner: opened.take(MAX_DATA_BYTES + 1), count: counted.clone() },
    );
    let head = input.fill_buf().map_err(unreadable)?;
    let bom = head.starts_with("\u{feff}".as_bytes());
    // Commas, or semicolons where the header has those and no comma (as some spreadsheets write).
    let header_line = head.split(|&b| b == b'\n').next().unwrap_or_default();
    let delimiter = if !header_line.contains(&b',') && header_line.contains(&b';') { b';' } else { b',' };
    if bom {
        input.consume(3);
    }
    let mut reader = csv::ReaderBuilder::new().delimiter(delimiter).has_headers(true).from_reader(input);
    let malformed = |e: &csv::Error| DataError::Malformed {
        file: file.to_owned(),
        line: e.position().map_or(1, csv::Position::line),
        reason: e.to_string(),
    };
    let header = reader.headers().map_err(|e| malformed(&e))?.clone();
    if header.is_empty() || header.iter().all(str::is_empty) {
        return Err(DataError::Empty {
            file: file.to_owned(),
            what: "the file is empty: it needs a header row and rows of numbers",
        });
    }
    if header.iter().all(|cell| cell.trim().parse::<f64>().is_ok()) {
        return Err(DataError::NoHeader { file: file.to_owned() });
    }
    for spec in columns {
        let last = spec.first + spec.width - 1;
        if spec.first == 0 || last > header.len() {
            return Err(DataError::NoColumn {
                file: file.to_owned(),
                columns: header.len(),
                asked: if spec.first == 0 { 0 } else { last },
                name: spec.name.clone(),
            });
        }
        for column in spec.first..=last {
            let cell = &header[column - 1];
            if let Some(unit) = header_unit(cell)
                && Unit::parse(unit) != Some(spec.unit)
            {
                return Err(DataError::HeaderUnit {
                    file: file.to_owned(),
                    column,
                    header: cell.to_owned(),
                    unit: spec.unit.text(),
                });
            }
        }
    }
    let mut cells: Vec<Cells> = columns.iter().map(|_| Cells::new()).collect();
    let mut rows = 0;
    let mut record = csv::StringRecord::new();
    let mut time_before: Vec<Option<f64>> = vec![None; columns.len()];
    while reader.read_record(&mut record).map_err(|e| match e.kind() {
        csv::ErrorKind::UnequalLengths { pos, expected_len, len } => DataError::RowLength {
            file: file.to_owned(),
            line: pos.as_ref().map_or(0, csv::Position::line),
            expected: usize::try_from(*expected_len).unwrap_or(usize::MAX),
            found: usize::try_from(*len).unwrap_or(usize::MAX),
        },
        _ => malformed(&e),
    })? {
        let line = record.position().map_or(0, csv::Position::line);
        for (n, spec) in columns.iter().enumerate() {
            for column in spec.first..spec.first + spec.width {
                let cell = record.get(column - 1).unwrap_or_default();
                let x = cells[n].push(cell).ok_or_else(|| DataError::NotNumber {
                    file: file.to_owned(),
                    line,
                    column,
                    cell: cell.to_owned(),
                })?;
                if spec.unit.quantity() == Quantity::Time {
                    let now = spec.unit.standard(x);
                    if let Some(before) = time_before[n]
                        && now <= before
                    {
                        return Err(DataError::TimeBackwards { file: file.to_owned(), line, column, before, now });
                    }
                    time_before[n] = Some(now);
                }
            }
        }
        rows += 1;
    }
    if counted.get() > MAX_DATA_BYTES {
        return Err(DataError::TooLarge { file: file.to_owned(), max: MAX_DATA_BYTES });
    }
    if rows == 0 {
        return Err(DataError::Empty {
            file: file.to_owned(),
            what: "the file has a header but no rows of numbers under it",
        });
    }
    for column in &mut cells {
        column.shrink_to_fit();
    }
    Ok(Table {
        file: file.to_owned(),
        rows,
        bytes: counted.get(),
        columns: columns.iter().cloned().zip(cells).collect(),
    })
}

/// The unit a header's cell names in parentheses, `Gyroscope X (deg/s)` → `deg/s`.
fn header_unit(cell: &str) -> Option<&str> {
    let open = cell.rfind('(')?;
    let close = cell[open..].find(')')? + open;
    Some(&cell[open + 1..close])
}

/// A reader that counts the bytes read through it.
struct Counted<R> {
    inner: R,
    count: std::rc::Rc<std::cell::Cell<u64>>,
}

impl<R: Read> Read for Counted<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.count.set(self.count.get() + n as u64);
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use proptest::prelude::*;

    use super::*;

    /// The number a cell's text is, as a column keeps it.
    fn kept(text: &str) -> Option<f64> {
        let mut cells = Cells::new();
        let x = cells.push(text)?;
        assert_eq!(cells.get(0).to_bits(), x.to_bits(), "{text}: the cell kept is the number returned");
        Some(x)
    }

    proptest! {
        /// Every decimal a log may write, kept as digits and a power of ten, is the `f64` its
        /// text parses to, to the bit: signs, points anywhere, leading zeros, exponents.
        #[test]
        fn a_decimal_kept_compactly_is_the_number_its_text_parses_to(
            sign in prop::sample::select(vec!["", "-", "+"]),
            whole in "[0-9]{0,10}",
            fraction in prop::option::of("[0-9]{0,12}"),
            exponent in prop::option::of((prop::sample::select(vec!["e", "E"]), -30_i32..30)),
        ) {
            let mut text = format!("{sign}{whole}");
            if let Some(fraction) = &fraction {
                text = format!("{text}.{fraction}");
            }
            if let Some((e, power)) = exponent {
                text = format!("{text}{e}{power}");
            }
            let parsed = text.parse::<f64>().ok().filter(|x| x.is_finite());
            prop_assert_eq!(kept(&text).map(f64::to_bits), parsed.map(f64::to_bits), "{}", text);
        }
    }

    #[test]
    fn what_digits_cannot_say_is_kept_as_an_f64_and_what_is_no_number_is_refused() {
        let cases = [
            ("0.01644619", true),
            ("-0.1517251", true),
            ("-0.000000", true),
            ("1.5e-3", true),
            ("2147483647", true),
            ("2147483648", false),
            ("0.03007890712", false),
            ("1e40", false),
            (" 3.25 ", true),
        ];
        for (text, compact) in cases {
            let mut cells = Cells::new();
            let x = cells.push(text).unwrap();
            assert_eq!(x.to_bits(), text.trim().parse::<f64>().unwrap().to_bits(), "{text}");
            assert_eq!(matches!(cells, Cells::Decimal { .. }), compact, "{text}");
        }
        assert!(kept("-0").unwrap().is_sign_negative(), "-0 stays -0");
        for text in ["", "-", ".", "e5", "1e", "1.2.3", "0x10", "nan", "inf", "-infinity", "1,5", "١٢"] {
            assert_eq!(kept(text), None, "{text:?}");
        }
        // A column that stops fitting keeps every number it had.
        let mut cells = Cells::new();
        let texts = ["1.25", "-7", "0.000001", "123456789012", "4.5"];
        for text in texts {
            cells.push(text).unwrap();
        }
        assert!(matches!(cells, Cells::Float(_)));
        let numbers: Vec<f64> = (0..cells.len()).map(|i| cells.get(i)).collect();
        assert_eq!(numbers, texts.map(|t| t.parse::<f64>().unwrap()));
    }
}
