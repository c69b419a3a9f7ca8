//! The lesson's own functions, `define NAME(PARAMETER, …) = EXPRESSION`: defined once, called
//! like a built-in function.
//!
//! A body is evaluated at each call, with its parameters bound to the values of the call's
//! arguments and no other bound name (not a caller's `t`, nor a caller's parameters), and every
//! other name as it is at the call. A body may call the functions defined before it, so it
//! cannot recurse, and what one call may cost is known when the function is defined: its terms,
//! with those of the functions it calls, and how deeply definitions call definitions. Both are
//! bounded, so that `f2(x) = f1(x) + f1(x)`, `f3(x) = f2(x) + f2(x)`, … cannot double the work
//! of a call forty times over.

use super::state::Definition;
use super::{Entity, Evaluator, Result, functions};
use crate::error::{Error, ErrorKind};
use crate::limits::{MAX_DEFINITION_DEPTH, MAX_DEFINITION_TERMS, MAX_PARAMETERS};
use crate::source::Span;
use crate::syntax::ast::{Expr, ExprKind, Name};
use crate::syntax::suggestion::suggest;
use crate::value::Value;

impl Evaluator<'_> {
    /// Defines the function `name`.
    ///
    /// # Errors
    ///
    /// If the name is a built-in function's or is taken, two parameters share a name, the body
    /// calls the function itself or one that does not exist, or a call would cost more than
    /// [`MAX_DEFINITION_TERMS`] terms or nest definitions deeper than [`MAX_DEFINITION_DEPTH`].
    pub fn define_function(&mut self, name: &Name, parameters: &[Name], body: &Expr) -> Result<()> {
        if functions::get(&name.text).is_some() {
            return Err(Error::new(name.span, ErrorKind::BuiltinFunctionName { name: name.text.clone() }));
        }
        let checked = check_parameters(parameters).and_then(|()| self.cost(name, body)).and_then(|(terms, depth)| {
            if terms > MAX_DEFINITION_TERMS {
                return Err(Error::new(body.span, ErrorKind::DefinitionTooLarge { terms, max: MAX_DEFINITION_TERMS }));
            }
            if depth > MAX_DEFINITION_DEPTH {
                return Err(Error::new(body.span, ErrorKind::DefinitionTooDeep { max: MAX_DEFINITION_DEPTH }));
            }
            Ok((terms, depth))
        });
        // A function whose definition is wrong is still defined, so that its calls say so
        // rather than that no such function exists.
        let (terms, depth) = *checked.as_ref().unwrap_or(&(1, 1));
        let definition = Definition {
            name: name.text.clone(),
            span: name.span,
            parameters: parameters.iter().map(|p| p.text.clone()).collect(),
            body: body.clone(),
            terms,
            depth,
            broken: checked.is_err(),
        };
        self.define(name, Entity::Function(self.names.functions.len()))?;
        self.names.functions.push(definition);
        checked.map(|_| ())
    }

    /// The terms evaluating `expr` takes, counting each call of a lesson's function as the terms
    /// of its body: what `expect … throughout` counts at each frame.
    #[must_use]
    pub fn terms(&self, expr: &Expr) -> u64 {
        let mut terms = 0_u64;
        expr.visit(&mut |e| {
            terms = terms.saturating_add(1);
            if let ExprKind::Call(function, _) = &e.kind
                && let Some(definition) = self.definition(&function.text)
            {
                terms = terms.saturating_add(definition.terms);
            }
        });
        terms
    }

    /// In a `together`, the first frame or vector other than `own` that `expr` names, directly or
    /// in the body of a function it calls: an expression evaluated step by step through a
    /// motion (an `integrate`'s ω, a `follow`'s formula) would read it as it is when the line is
    /// carried out, before or after the motions beside it, not as it moves alongside.
    ///
    /// # Errors
    ///
    /// That name, inside a `together`.
    pub fn no_moving_names(&self, expr: &Expr, own: &str, statement: &'static str) -> Result<()> {
        if !self.in_together() {
            return Ok(());
        }
        let mut found: Option<crate::syntax::ast::Name> = None;
        let mut seen = |e: &Expr, skip: &[String]| {
            if let ExprKind::Name(name) = &e.kind
                && found.is_none()
                && name.text != own
                && !skip.contains(&name.text)
                && matches!(self.names.entities.get(&name.text), Some((Entity::Frame(_) | Entity::Vector(_), _)))
            {
                found = Some(name.clone());
            }
        };
        expr.visit(&mut |e| seen(e, &[]));
        // The functions it calls, and those they call: a body calls only earlier definitions,
        // so one pass from the last to the first finds them all.
        let mut called: Vec<String> = Vec::new();
        let calls = |e: &Expr, called: &mut Vec<String>| {
            if let ExprKind::Call(f, _) = &e.kind {
                called.push(f.text.clone());
            }
        };
        expr.visit(&mut |e| calls(e, &mut called));
        for definition in self.names.functions.iter().rev() {
            if called.contains(&definition.name) {
                definition.body.visit(&mut |e| seen(e, &definition.parameters));
                definition.body.visit(&mut |e| calls(e, &mut called));
            }
        }
        match found {
            Some(name) => Err(Error::new(name.span, ErrorKind::MovesInTogether { name: name.text.clone(), statement })),
            None => Ok(()),
        }
    }

    /// The name of a frame or a vector.
    fn entity_name(&self, entity: Entity) -> String {
        match entity {
            Entity::Frame(index) => self.scene.frames[index].name.clone(),
            Entity::Vector(index) => self.scene.vectors[index].name.clone(),
            _ => unreachable!("only frames and vectors are passed on by name"),
        }
    }

    /// The function `name` the lesson defined, if it did.
    fn definition(&self, name: &str) -> Option<&Definition> {
        match self.names.entities.get(name) {
            Some((Entity::Function(index), _)) => self.names.functions.get(*index),
            _ => None,
        }
    }

    /// What one call of a body costs, in terms and depth of definitions, checking that each
    /// function it calls exists and is not the one being defined.
    fn cost(&self, defining: &Name, body: &Expr) -> Result<(u64, usize)> {
        let (mut terms, mut depth) = (0_u64, 1_usize);
        let mut problem = None;
        body.visit(&mut |e| {
            terms = terms.saturating_add(1);
            let ExprKind::Call(function, _) = &e.kind else { return };
            if problem.is_some() || functions::get(&function.text).is_some() {
                return;
            }
            if let Some(called) = self.definition(&function.text) {
                terms = terms.saturating_add(called.terms);
                depth = depth.max(called.depth + 1);
            } else if function.text == defining.text {
                problem = Some(Error::new(function.span, ErrorKind::CallsItself { name: function.text.clone() }));
            } else {
                problem = Some(self.unknown_function(function));
            }
        });
        problem.map_or(Ok((terms, depth)), Err)
    }

    /// The error for a call of a function that is neither built in nor defined.
    pub(super) fn unknown_function(&self, function: &Name) -> Error {
        let all =
            functions::FUNCTIONS.iter().map(|f| f.name).chain(self.names.functions.iter().map(|d| d.name.as_str()));
        let suggestion = suggest(&function.text, all.clone());
        let functions = all.map(str::to_owned).collect();
        Error::new(function.span, ErrorKind::UnknownFunction { name: function.text.clone(), suggestion, functions })
    }

    /// The value of a call of the lesson's function `name`, if it defined one by that name.
    pub(super) fn call_definition(&self, call: &Expr, name: &Name, args: &[Expr]) -> Option<Result<Value>> {
        let definition = self.definition(&name.text)?;
        if definition.broken {
            let kind = ErrorKind::BrokenFunction { name: definition.name.clone(), definition: definition.span };
            return Some(Err(Error::new(name.span, kind)));
        }
        if args.len() != definition.parameters.len() {
            let kind = ErrorKind::DefinitionArguments {
                name: definition.name.clone(),
                parameters: definition.parameters.clone(),
                found: args.len(),
                definition: definition.span,
            };
            return Some(Err(Error::new(name.span, kind)));
        }
        let values = match args.iter().map(|arg| self.value(arg)).collect::<Result<Vec<_>>>() {
            Ok(values) => values,
            Err(error) => return Some(Err(error)),
        };
        // A parameter whose argument names a frame or a vector stands for it too, where a
        // function wants the frame itself (`world_orientation(c)`), not its value.
        let aliases = definition
            .parameters
            .iter()
            .zip(args)
            .filter_map(|(parameter, arg)| {
                let name = arg.word_name()?;
                let entity = self.lookup(name, "frame or vector").ok()?;
                matches!(entity, Entity::Frame(_) | Entity::Vector(_))
                    .then(|| (parameter.clone(), self.entity_name(entity)))
            })
            .collect();
        let bound = definition.parameters.iter().cloned().zip(values).collect();
        let outer = self.bound.replace(bound);
        let outer_aliases = self.aliases.replace(aliases);
        let result = self.value(&definition.body);
        self.bound.replace(outer);
        self.aliases.replace(outer_aliases);
        Some(result.map_err(|error| within(error, &definition.name, call.span)))
    }
}

/// Checks that there are at most [`MAX_PARAMETERS`], and that no two share a name.
fn check_parameters(parameters: &[Name]) -> Result<()> {
    if let Some(extra) = parameters.get(MAX_PARAMETERS) {
        return Err(Error::new(extra.span, ErrorKind::TooManyParameters { max: MAX_PARAMETERS }));
    }
    for (index, parameter) in parameters.iter().enumerate() {
        if let Some(first) = parameters[..index].iter().find(|p| p.text == parameter.text) {
            let kind = ErrorKind::Duplicate { name: parameter.text.clone(), first: first.span };
            return Err(Error::new(parameter.span, kind));
        }
    }
    Ok(())
}

/// An error in the body of `function`, seen from the call at `call`: it still points into the
/// body, and says which call of the lesson led there.
fn within(error: Error, function: &str, call: Span) -> Error {
    let kind = match *error.kind {
        ErrorKind::InDefinition { mut through, inner, .. } => {
            through.insert(0, function.to_owned());
            ErrorKind::InDefinition { call, through, inner }
        }
        inner => ErrorKind::InDefinition { call, through: vec![function.to_owned()], inner: Box::new(inner) },
    };
    Error::new(error.span, kind)
}
