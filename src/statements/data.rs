//! `data NAME from FILE with COLUMN = columns FIRST to LAST in UNIT, …`: a table of samples, such
//! as a real IMU's log, read from a CSV file beside the lesson (see [`crate::data`]).

use super::statement::{Statement, Syntax};
use crate::data::{self, ColumnSpec, DataError, Quantity, Unit};
use crate::error::{Error, ErrorKind};
use crate::eval::{Entity, Evaluator};
use crate::source::Span;
use crate::syntax::TokenKind;
use crate::syntax::ast::{Expr, Name, Text};
use crate::syntax::parser::Parser;
use crate::value::Value;

/// The statement.
#[derive(Debug, Clone, PartialEq)]
pub struct Data {
    /// The table's name.
    pub name: Name,
    /// The file, relative to the lesson's folder.
    pub file: Text,
    /// The columns it takes.
    pub columns: Vec<Column>,
}

/// One column asked for, as written.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    /// Its name in the lesson.
    pub name: Name,
    /// The first of its columns in the file, from 1.
    pub first: Expr,
    /// The last, for a vector.
    pub last: Option<Expr>,
    /// Their unit.
    pub unit: Unit,
    /// Where it is written.
    pub span: Span,
}

impl Statement for Data {
    const SYNTAX: Syntax = Syntax {
        keyword: "data",
        forms: &[
            "data NAME from FILE with COLUMN = column N in UNIT",
            "data NAME from FILE with COLUMN = columns FIRST to LAST in UNIT",
        ],
        summary: "reads a table of samples (a CSV file with a header) from beside the lesson, its columns named and given units: `imu.gyro` is then a series",
    };

    fn parse(p: &mut Parser<'_>) -> Result<Self, Error> {
        let name = p.name("the table's name")?;
        p.keyword(&["from"])?;
        let file = p.text()?;
        p.keyword(&["with"])?;
        let mut columns = Vec::new();
        loop {
            let start = p.peek().span.start;
            let column = p.name("a name for the column")?;
            p.equals("the column's place")?;
            let (first, last) = match p.keyword(&["column", "columns"])? {
                "column" => (p.expr()?, None),
                _ => {
                    let first = p.expr()?;
                    p.keyword(&["to"])?;
                    (first, Some(p.expr()?))
                }
            };
            p.keyword(&["in"])?;
            let unit = unit(p)?;
            columns.push(Column { name: column, first, last, unit, span: Span { start, end: p.previous_end() } });
            if !p.eat_kind(&TokenKind::Comma) {
                break;
            }
        }
        Ok(Self { name, file, columns })
    }

    fn evaluate(&self, ev: &mut Evaluator<'_>, _: Span) -> Result<(), Error> {
        let mut specs = Vec::with_capacity(self.columns.len());
        for column in &self.columns {
            let first = whole_column(ev, &column.first)?;
            let width = match &column.last {
                None => 1,
                Some(last) => {
                    let last = whole_column(ev, last)?;
                    if last != first + 2 {
                        return Err(Error::new(column.span, ErrorKind::ColumnWidth { found: last + 1 - first.min(last) }));
                    }
                    3
                }
            };
            if width == 3 && column.unit.quantity() == Quantity::Time {
                return Err(Error::new(column.span, ErrorKind::ColumnWidth { found: 3 }));
            }
            if let Some(other) = self.columns.iter().take_while(|c| c.span != column.span).find(|c| c.name.text == column.name.text) {
                return Err(Error::new(column.name.span, ErrorKind::Duplicate { name: column.name.text.clone(), first: other.name.span }));
            }
            specs.push(ColumnSpec { name: column.name.text.clone(), first, width, unit: column.unit });
        }
        let path = data::locate(std::path::Path::new(ev.source().name()), &self.file.text)
            .map_err(|error| Error::new(self.file.span, ErrorKind::Data(error)))?;
        // All the tables of a lesson count towards one limit, after each is read (one alone is
        // held to it while it is read): a `repeat` of `data` cannot read a file a thousand times.
        let table = data::read(&path, &self.file.text, &specs)
            .map_err(|error| {
                // A column's own fault points at the column; the rest at the file.
                let span = match &error {
                    DataError::NoColumn { name, .. } => self.column_span(name),
                    DataError::HeaderUnit { column, .. } => {
                        specs.iter().find(|s| (s.first..s.first + s.width).contains(column)).and_then(|s| self.column_span(&s.name))
                    }
                    _ => None,
                };
                Error::new(span.unwrap_or(self.file.span), ErrorKind::Data(error))
            })?;
        ev.count_data(self.file.span, table.bytes)?;
        let rows = table.rows as f64;
        let seconds = table
            .columns
            .iter()
            .position(|(spec, _)| spec.unit.quantity() == Quantity::Time)
            .map(|time| table.number(time, table.rows - 1, 0) - table.number(time, 0, 0));
        let index = ev.push_table(&self.name.text, table);
        ev.define(&self.name, Entity::Table(index))?;
        let definition = format!("data {}", self.name.text);
        let rows_name = Name { text: format!("{}_rows", self.name.text), span: self.name.span };
        ev.define_value(&rows_name, Entity::Let(Value::Number(rows)), &definition)?;
        if let Some(seconds) = seconds {
            let seconds_name = Name { text: format!("{}_seconds", self.name.text), span: self.name.span };
            ev.define_value(&seconds_name, Entity::Let(Value::Number(seconds)), &definition)?;
        }
        Ok(())
    }
}

impl Data {
    fn column_span(&self, name: &str) -> Option<Span> {
        self.columns.iter().find(|c| c.name.text == name).map(|c| c.span)
    }
}

/// A column's number, from 1.
fn whole_column(ev: &Evaluator<'_>, expr: &Expr) -> Result<usize, Error> {
    let found = ev.number(expr)?;
    if found.fract() != 0.0 || !(1.0..=10_000.0).contains(&found) {
        return Err(Error::new(expr.span, ErrorKind::ColumnNumber(found)));
    }
    Ok(found as usize)
}

/// A unit: `s`, `ms`, `deg/s`, `rad/s`, `g`, `m/s^2`.
fn unit(p: &mut Parser<'_>) -> Result<Unit, Error> {
    let start = p.peek().span;
    let mut written = String::new();
    while let TokenKind::Word(_) | TokenKind::Slash | TokenKind::Caret | TokenKind::Number(_) = p.peek_kind() {
        let token = p.advance();
        written.push_str(p.source().slice(token.span));
        if Unit::parse(&written).is_some() && !matches!(p.peek_kind(), TokenKind::Slash | TokenKind::Caret) {
            break;
        }
    }
    Unit::parse(&written).ok_or_else(|| {
        let units: Vec<&str> = Unit::ALL.iter().map(|(text, _)| *text).collect();
        Error::new(start.to(Span { start: start.start, end: p.previous_end().max(start.end) }), ErrorKind::UnknownDataUnit {
            found: written,
            units,
        })
    })
}
