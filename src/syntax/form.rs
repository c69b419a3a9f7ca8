//! The written form of a statement, as help shows it: `rotate TARGET by QUATERNION [right]
//! [frames N]`. Forms are read into [`Item`]s, from which the words that end an expression, the
//! options a statement may still take and the lessons the grammar fuzzer writes are all derived.
//!
//! The notation: a lowercase word is written as it is; `a|b` is one of the words; `[…]` may be
//! left out; `=`, `<` and `>` are themselves; a word in capitals is a slot, whose kind is
//! [`Slot::of`] its name.

/// What fills a slot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// A name being defined, or the name of a frame or vector: `NAME`, `FRAME`, `OTHER`,
    /// `TARGET`, `PARENT`.
    Name,
    /// A string in double or triple quotes: `TITLE`, `MARKDOWN`, `QUESTION`, `HINT`, `TEXT`.
    Text,
    /// One of the twelve axis sequences, written as a word: `SEQUENCE`.
    Sequence,
    /// A colour's name: `COLOR`.
    Color,
    /// A unit of a table's column, `deg/s`: `UNIT`.
    Unit,
    /// An axis or a tuple, written without a space inside: `AXIS`, `ANGLES`.
    Atom,
    /// A function's name and its parameters, `f(a, b)`: `FUNCTION(PARAMETERS)`.
    Signature,
    /// Any expression: every other slot.
    Expression,
}

impl Slot {
    /// The kind of a slot from its name.
    #[must_use]
    pub fn of(name: &str) -> Slot {
        match name {
            "NAME" | "FRAME" | "OTHER" | "TARGET" | "PARENT" | "COLUMN" => Slot::Name,
            "TITLE" | "MARKDOWN" | "QUESTION" | "HINT" | "TEXT" | "FILE" => Slot::Text,
            "SEQUENCE" => Slot::Sequence,
            "COLOR" => Slot::Color,
            "UNIT" => Slot::Unit,
            "AXIS" | "ANGLES" => Slot::Atom,
            "FUNCTION(PARAMETERS)" => Slot::Signature,
            _ => Slot::Expression,
        }
    }
}

/// One part of a form.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Item {
    /// One of these words (one word, most often).
    Words(Vec<&'static str>),
    /// `=`, `<` or `>`.
    Symbol(&'static str),
    /// A slot, with the name it is written with.
    Slot(Slot, &'static str),
    /// Parts that may be left out.
    Optional(Vec<Item>),
}

/// Reads a form. A malformed form is a bug in this program, caught by the tests that read every
/// form there is.
///
/// # Panics
///
/// On an unbalanced `[` or `]`.
#[must_use]
pub fn read(form: &'static str) -> Vec<Item> {
    let mut stack: Vec<Vec<Item>> = vec![Vec::new()];
    let mut rest = form;
    while !rest.is_empty() {
        rest = rest.trim_start();
        if let Some(after) = rest.strip_prefix('[') {
            stack.push(Vec::new());
            rest = after;
            continue;
        }
        if let Some(after) = rest.strip_prefix(']') {
            let group = stack.pop().expect("a `]` closes a `[`");
            stack.last_mut().expect("a `]` closes a `[`").push(Item::Optional(group));
            rest = after;
            continue;
        }
        let end = rest.find([' ', '[', ']']).unwrap_or(rest.len());
        let (token, after) = rest.split_at(end);
        rest = after;
        if token.is_empty() {
            continue;
        }
        let item = match token {
            "=" | "<" | ">" => Item::Symbol(token),
            _ if token.chars().next().is_some_and(|c| c.is_ascii_uppercase()) => Item::Slot(Slot::of(token), token),
            _ => Item::Words(token.split('|').collect()),
        };
        stack.last_mut().expect("the outermost group").push(item);
    }
    assert_eq!(stack.len(), 1, "every `[` is closed in {form:?}");
    stack.pop().expect("the outermost group")
}

/// The words that may follow a value slot (an expression or an atom) in `form`: they end the
/// expression, so that `q frames 30` is not read as a product of `q` and `frames`.
#[must_use]
pub fn words_after_values(form: &[Item]) -> Vec<&'static str> {
    let mut out = Vec::new();
    collect_after_values(form, &[], &mut out);
    out
}

fn collect_after_values(items: &[Item], after: &[&Item], out: &mut Vec<&'static str>) {
    for (index, item) in items.iter().enumerate() {
        match item {
            Item::Slot(Slot::Expression | Slot::Atom, _) => {
                let rest: Vec<&Item> = items[index + 1..].iter().chain(after.iter().copied()).collect();
                first_words(&rest, out);
            }
            Item::Optional(inner) => {
                let rest: Vec<&Item> = items[index + 1..].iter().chain(after.iter().copied()).collect();
                collect_after_values(inner, &rest, out);
            }
            _ => {}
        }
    }
}

/// The words a sequence of items may start with: through optional parts, up to the first part
/// that must be there.
fn first_words(items: &[&Item], out: &mut Vec<&'static str>) {
    for item in items {
        match item {
            Item::Words(words) => {
                push_new(out, words);
                return;
            }
            Item::Optional(inner) => {
                let inner: Vec<&Item> = inner.iter().collect();
                first_words(&inner[..1.min(inner.len())], out);
            }
            Item::Symbol(_) | Item::Slot(..) => return,
        }
    }
}

/// The words that start the optional parts of a form: what may still follow a statement, for
/// "did you mean" at the end of a line.
#[must_use]
pub fn option_words(form: &[Item]) -> Vec<&'static str> {
    let mut out = Vec::new();
    for item in form {
        if let Item::Optional(inner) = item
            && let Some(Item::Words(words)) = inner.first()
        {
            push_new(&mut out, words);
        }
    }
    out
}

fn push_new(out: &mut Vec<&'static str>, words: &[&'static str]) {
    for word in words {
        if !out.contains(word) {
            out.push(word);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_form_reads_into_words_slots_and_options() {
        let form = read("rotate TARGET global|local AXIS ANGLE [right] [frames N]");
        assert_eq!(form[0], Item::Words(vec!["rotate"]));
        assert_eq!(form[1], Item::Slot(Slot::Name, "TARGET"));
        assert_eq!(form[2], Item::Words(vec!["global", "local"]));
        assert_eq!(form[5], Item::Optional(vec![Item::Words(vec!["right"])]));
        assert_eq!(form[6], Item::Optional(vec![Item::Words(vec!["frames"]), Item::Slot(Slot::Expression, "N")]));
    }

    #[test]
    fn the_words_after_a_value_end_it() {
        let form = read("ask QUESTION answer VALUE [within TOLERANCE] [hint HINT]");
        assert_eq!(words_after_values(&form), ["within", "hint"]);
        let form = read("drift NAME about AXIS by ANGLE steps N [every K]");
        assert_eq!(words_after_values(&form), ["by", "steps", "every"]);
        assert_eq!(option_words(&form), ["every"]);
        let form = read("expect LEFT = RIGHT [within TOLERANCE] [up to sign]");
        assert_eq!(words_after_values(&form), ["within", "up"]);
    }
}
