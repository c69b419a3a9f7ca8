//! The first stage: a lesson's text → tokens → the syntax of its expressions, every part with
//! its span. The statements' own syntax is defined with each statement, in
//! [`crate::statements`], on top of the [`parser::Parser`] defined here.

pub mod ast;
mod expression;
pub mod form;
pub mod lexer;
pub mod parser;
pub mod suggestion;
pub use lexer::TokenKind;
