//! What a lesson's names stand for: defining them, binding them for a while, and looking
//! them up, with a suggestion for a name mistyped.

use super::state::Entity;
use super::{Evaluator, Result, builtins, wrong_kind};
use crate::error::{Error, ErrorKind};
use crate::limits::MAX_NAMES;
use crate::syntax::ast::Name;
use crate::syntax::suggestion::suggest;
use crate::value::Value;

impl Evaluator<'_> {
    /// Binds `name` to `value` until [`Evaluator::unbind`].
    pub fn bind(&self, name: &str, value: Value) {
        self.bound.borrow_mut().push((name.to_owned(), value));
    }
    /// Gives the newest bound name another value.
    pub fn rebind(&self, value: Value) {
        if let Some(last) = self.bound.borrow_mut().last_mut() {
            last.1 = value;
        }
    }
    /// Ends the newest binding.
    pub fn unbind(&self) {
        self.bound.borrow_mut().pop();
    }
    /// Notes that the statements carried out from now on repeat, until [`Evaluator::leave_repeat`]:
    /// none of them may define a name.
    pub fn enter_repeat(&mut self) {
        self.repeating += 1;
    }
    /// Notes that a `repeat` has ended.
    pub fn leave_repeat(&mut self) {
        self.repeating = self.repeating.saturating_sub(1);
    }
    /// Evaluates `work` with `name` bound to `value`, as the name's meaning there.
    pub fn with_bound<T>(&self, name: &str, value: Value, work: impl FnOnce(&Self) -> T) -> T {
        self.bound.borrow_mut().push((name.to_owned(), value));
        let result = work(self);
        self.bound.borrow_mut().pop();
        result
    }
    /// Defines a name.
    ///
    /// # Errors
    ///
    /// If the name is built in, already defined, or one too many.
    pub fn define(&mut self, name: &Name, entity: Entity) -> Result<()> {
        if let Some(builtin) = builtins::get(&name.text) {
            let kind = ErrorKind::ReservedName { name: name.text.clone(), meaning: builtin.meaning };
            return Err(Error::new(name.span, kind));
        }
        if let Some((_, first)) = self.names.entities.get(&name.text) {
            return Err(Error::new(name.span, ErrorKind::Duplicate { name: name.text.clone(), first: *first }));
        }
        if self.repeating > 0 {
            return Err(Error::new(name.span, ErrorKind::DefinedInRepeat { name: name.text.clone() }));
        }
        if self.names.entities.len() >= MAX_NAMES {
            let what = "frames, vectors, values, symbols, tables and functions";
            return Err(Error::new(name.span, ErrorKind::TooMany { what, max: MAX_NAMES }));
        }
        self.names.entities.insert(name.text.clone(), (entity, name.span));
        Ok(())
    }
    /// Defines a `let` or `symbol`, which the narration lists with its definition.
    ///
    /// # Errors
    ///
    /// As [`Evaluator::define`].
    pub fn define_value(&mut self, name: &Name, entity: Entity, definition: &str) -> Result<()> {
        self.define(name, entity)?;
        self.names.values.push((name.text.clone(), definition.to_owned()));
        Ok(())
    }
    /// Defines a value that a statement makes for itself (`FRAME_error`), inside a `repeat`
    /// too: the statement gives it its new value when it runs again.
    ///
    /// # Errors
    ///
    /// As [`Evaluator::define`], but for being inside a `repeat`.
    pub fn define_value_anywhere(&mut self, name: &Name, entity: Entity, definition: &str) -> Result<()> {
        let repeating = std::mem::take(&mut self.repeating);
        let result = self.define_value(name, entity, definition);
        self.repeating = repeating;
        result
    }
    /// What defined a `let` or `symbol`: the text of its definition.
    #[must_use]
    pub fn defined_by(&self, name: &str) -> Option<&String> {
        self.names.values.iter().find(|(value, _)| value == name).map(|(_, definition)| definition)
    }
    /// The value of a `let`.
    ///
    /// # Errors
    ///
    /// If the name is not defined, or not by a `let`.
    pub fn let_value(&self, name: &Name) -> Result<Value> {
        match self.lookup(name, "value")? {
            Entity::Let(value) => Ok(value),
            other => Err(wrong_kind(name, other, "value")),
        }
    }
    /// Gives the value `name` (a `let`, or a plot's latest point) a new value, if it is one.
    pub fn set_value_of(&mut self, name: &str, value: Value) {
        if let Some((entity @ Entity::Let(_), _)) = self.names.entities.get_mut(name) {
            *entity = Entity::Let(value);
        }
    }
    /// Gives the `let` `name` a new value; it must be one, checked by [`Evaluator::let_value`].
    pub fn set_value(&mut self, name: &Name, value: Value) {
        if let Some((entity @ Entity::Let(_), _)) = self.names.entities.get_mut(&name.text) {
            *entity = Entity::Let(value);
        }
    }
    /// The `symbol`s defined so far, with their values and definitions, in order.
    #[must_use]
    pub fn symbols(&self) -> Vec<(String, f64, String)> {
        self.names
            .values
            .iter()
            .filter_map(|(symbol, definition)| match self.names.entities.get(symbol) {
                Some((Entity::Symbol(value), _)) => Some((symbol.clone(), *value, definition.clone())),
                _ => None,
            })
            .collect()
    }
    /// What a name stands for.
    ///
    /// # Errors
    ///
    /// If it is not defined; the nearest defined name is suggested.
    pub fn lookup(&self, name: &Name, wanted: &'static str) -> Result<Entity> {
        let aliased =
            self.aliases.borrow().iter().rev().find(|(parameter, _)| *parameter == name.text).map(|(_, n)| n.clone());
        match self.names.entities.get(aliased.as_ref().unwrap_or(&name.text)) {
            Some((entity, _)) => Ok(*entity),
            None => {
                let suggestion = suggest(&name.text, self.names.entities.keys().map(String::as_str));
                Err(Error::new(name.span, ErrorKind::UnknownName { name: name.text.clone(), wanted, suggestion }))
            }
        }
    }
    /// The index of the frame a name stands for.
    ///
    /// # Errors
    ///
    /// If it is not defined, or not a frame.
    pub fn frame(&self, name: &Name) -> Result<usize> {
        match self.lookup(name, "frame")? {
            Entity::Frame(index) => Ok(index),
            other => Err(wrong_kind(name, other, "frame")),
        }
    }
    /// The index of the vector a name stands for.
    ///
    /// # Errors
    ///
    /// If it is not defined, or not a vector.
    pub fn vector(&self, name: &Name) -> Result<usize> {
        match self.lookup(name, "vector")? {
            Entity::Vector(index) => Ok(index),
            other => Err(wrong_kind(name, other, "vector")),
        }
    }
    /// Leaves a `let` out of the narration's list of what a step changed.
    pub fn keep_quiet(&mut self, name: &str) {
        self.scene.quiet.push(name.to_owned());
    }
}
