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
    /// The columns asked for, with their values row by row, in the unit their quantity is kept
    /// in (`width` values a row).
    pub columns: Vec<(ColumnSpec, Vec<f64>)>,
}

impl Table {
    /// The column named `name`.
    #[must_use]
    pub fn column(&self, name: &str) -> Option<&(ColumnSpec, Vec<f64>)> {
        self.columns.iter().find(|(spec, _)| spec.name == name)
    }

    /// A column's row `k` (from 0): a number or the three of a vector.
    #[must_use]
    pub fn sample(&self, column: usize, k: usize) -> &[f64] {
        let (spec, values) = &self.columns[column];
        &values[k * spec.width..(k + 1) * spec.width]
    }

    /// A column summed up for `count`, `max`, `min` and `mean`: its numbers, or the lengths of
    /// its vectors; angular velocities are angles (a second).
    #[must_use]
    pub fn summary(&self, column: usize) -> Option<Series> {
        let (spec, values) = &self.columns[column];
        let angles = spec.unit.quantity() == Quantity::AngularVelocity;
        Series::of(values.chunks(spec.width).map(|row| row.iter().map(|x| x * x).sum::<f64>().sqrt()), angles)
    }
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
    let mut values: Vec<Vec<f64>> = columns.iter().map(|_| Vec::new()).collect();
    let mut rows = 0;
    let mut record = csv::StringRecord::new();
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
                let x = cell.trim().parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(|| {
                    DataError::NotNumber { file: file.to_owned(), line, column, cell: cell.to_owned() }
                })?;
                let x = spec.unit.standard(x);
                if spec.unit.quantity() == Quantity::Time
                    && let Some(&before) = values[n].last()
                    && x <= before
                {
                    return Err(DataError::TimeBackwards { file: file.to_owned(), line, column, before, now: x });
                }
                values[n].push(x);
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
    Ok(Table {
        file: file.to_owned(),
        rows,
        bytes: counted.get(),
        columns: columns.iter().cloned().zip(values).collect(),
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
