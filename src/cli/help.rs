//! `quatlesson help [TOPIC]`: a command's help, as clap writes it, or a statement's or a
//! function's forms and what it does, from the tables the parser and the evaluator are made of,
//! so that what help says is what the language is.

use std::fmt::Write as _;

use anyhow::bail;
use clap::CommandFactory;

use crate::eval::functions::FUNCTIONS;
use crate::statements::SYNTAXES;
use crate::syntax::suggestion::suggest;

/// Where the whole reference is, with examples.
const REFERENCE: &str = "lessons/README.md";

/// The help on `topic`: a command, a statement, a function (`slerp` is a statement and a
/// function), `statements` or `functions` for the lists; the program's help without one.
///
/// # Errors
///
/// If the topic is none of these.
pub fn help(topic: Option<&str>) -> anyhow::Result<String> {
    let mut cli = super::args::Cli::command();
    // Built, so that a command's usage line names the program: `quatlesson quiz …`.
    cli.build();
    let Some(topic) = topic else {
        let mut out = cli.render_long_help().to_string();
        let _ = write!(
            out,
            "\nThe lesson language: `quatlesson help statements`, `quatlesson help functions`, or \
             `quatlesson help WORD` for one statement or function; {REFERENCE} has it all, with examples.\n"
        );
        return Ok(out);
    };
    if let Some(command) = cli.find_subcommand_mut(topic) {
        return Ok(command.render_long_help().to_string());
    }
    let mut out = String::new();
    match topic {
        "statements" => {
            out.push_str("The statements, one a line (quatlesson help WORD for one):\n\n");
            for syntax in SYNTAXES {
                let _ = writeln!(out, "  {:<10} {}", syntax.keyword, syntax.summary);
            }
        }
        "functions" => {
            out.push_str("The functions (quatlesson help NAME for one):\n\n");
            for function in FUNCTIONS {
                let _ = writeln!(out, "  {:<18} {}", function.forms.join(", "), function.summary);
            }
        }
        _ => {
            for syntax in SYNTAXES.iter().filter(|s| s.keyword == topic) {
                let _ = writeln!(out, "statement `{}`: {}\n", syntax.keyword, syntax.summary);
                for form in syntax.forms {
                    let _ = writeln!(out, "  {form}");
                }
                out.push('\n');
            }
            for function in FUNCTIONS.iter().filter(|f| f.name == topic) {
                let _ = writeln!(out, "function `{}`: {}\n", function.name, function.summary);
                for form in function.forms {
                    let _ = writeln!(out, "  {form}");
                }
                out.push('\n');
            }
        }
    }
    if out.is_empty() {
        let commands: Vec<String> = cli.get_subcommands().map(|c| c.get_name().to_owned()).collect();
        let words = commands
            .iter()
            .map(String::as_str)
            .chain(SYNTAXES.iter().map(|s| s.keyword))
            .chain(FUNCTIONS.iter().map(|f| f.name));
        let hint = suggest(topic, words.chain(["statements", "functions"]))
            .map_or_else(String::new, |near| format!(" (did you mean `{near}`?)"));
        bail!(
            "no command, statement or function is called `{topic}`{hint}; `quatlesson help statements` and `quatlesson help functions` list them"
        );
    }
    let _ = writeln!(out, "The reference, with examples: {REFERENCE}.");
    Ok(out)
}
