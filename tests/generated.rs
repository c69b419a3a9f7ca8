//! A fuzzer that writes lessons from the grammar itself: every statement of
//! `quatlesson::statements::SYNTAXES`, instantiated from its written form, with expressions of
//! every function, unit and operator, in every shape up to the limits and past them: long flat
//! chains, deep nesting, wide tuples, long strings, many steps. Each lesson goes through the
//! whole path (parse, evaluate, values, narration, recording); nothing may panic, hang or
//! overflow the stack.
//!
//! The forms come from the library, so a statement added there is generated here with no change.
//! Most lessons are written to be valid (names defined before use, values of the kind a slot
//! wants), so that evaluation and recording are reached, not only the parser; some are hostile.
//!
//! `cargo test` runs a few hundred lessons. The long run:
//!
//! ```sh
//! QUATLESSON_GRAMMAR_CASES=100000 cargo test --release --test lib generated -- --nocapture
//! ```
//!
//! A lesson that fails is written to `target/fuzz-failures/`; keep it in `tests/fixtures/fuzz/`
//! so it is tested ever after.

use std::panic::AssertUnwindSafe;
use std::time::{Duration, Instant};

use quatlesson::eval::functions::FUNCTIONS;
use quatlesson::math::euler::SEQUENCES;
use quatlesson::model::Color;
use quatlesson::statements::SYNTAXES;
use quatlesson::syntax::form::{self, Item, Slot};

use crate::support::{Rng, Watchdog, exercise, project_path};

/// What a value slot wants.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Want {
    Number,
    Count,
    Tolerance,
    Angle,
    Vector,
    UnitQuat,
    Complex,
    Angles,
    /// An `accept` condition on `answer`.
    Condition,
    Any,
}

/// What a slot of a given name wants, by the names the forms use. Unknown slots (a statement
/// added later) get any value.
fn want_of(slot: &str) -> Want {
    match slot {
        "NUMBER" | "SECONDS" => Want::Number,
        "N" | "K" => Want::Count,
        "TOLERANCE" => Want::Tolerance,
        "ANGLE" => Want::Angle,
        "VECTOR" | "POINT" | "AXIS" | "DIRECTION" | "OMEGA" => Want::Vector,
        "QUATERNION" | "PRODUCT" | "EXACT" => Want::UnitQuat,
        "COMPLEX" => Want::Complex,
        "ANGLES" => Want::Angles,
        "CONDITION" => Want::Condition,
        _ => Want::Any,
    }
}

/// What a name defined by a statement is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Defines {
    Frame,
    Vector,
    Value,
    /// A function of the lesson, with its number of parameters.
    Function(usize),
}

struct Writer {
    rng: Rng,
    /// Whether this lesson is hostile: names and values at random, not as the slots want.
    hostile: bool,
    frames: Vec<String>,
    vectors: Vec<String>,
    values: Vec<String>,
    /// The lesson's functions, with their numbers of parameters.
    functions: Vec<(String, usize)>,
    /// How many names have been made, for fresh ones.
    made: usize,
    /// Names the statement being written defines: usable from the next statement on.
    pending: Vec<(String, Defines)>,
}

impl Writer {
    fn lesson(&mut self) -> String {
        let mut out = String::new();
        if !self.hostile {
            // Something to turn, from the start.
            out.push_str("frame f0\nvector v0 = (1, 0, 0)\nvector p0 = (1, 0.5, 0)\n");
            self.frames.push("f0".into());
            self.vectors.push("v0".into());
        }
        let statements = match self.rng.below(20) {
            0 if self.hostile => 2_100, // more steps than a lesson may have, with the steps below
            1 => 0,
            _ if self.hostile => 1 + self.rng.below(40),
            _ => 1 + self.rng.below(16),
        };
        let mut titled = false;
        // The blocks open, innermost last: `repeat` or `together`. A valid lesson closes each,
        // defines nothing inside a `repeat`, and starts no step inside a block.
        let mut open: Vec<&str> = Vec::new();
        for _ in 0..statements {
            let syntax = self.rng.pick(SYNTAXES);
            let keyword = syntax.keyword;
            if !self.hostile {
                let repeating = open.contains(&"repeat");
                let defines =
                    matches!(keyword, "frame" | "vector" | "let" | "symbol" | "map" | "drift" | "expand" | "integrate");
                if (keyword == "lesson" && std::mem::replace(&mut titled, true))
                    || (keyword == "end" && open.is_empty())
                    || (repeating && defines)
                    || (!open.is_empty() && matches!(keyword, "step" | "lesson"))
                {
                    continue;
                }
            }
            let form = *self.rng.pick(syntax.forms);
            out.push_str(&self.statement(keyword, &form::read(form)));
            out.push('\n');
            match keyword {
                "repeat" | "together" => open.push(keyword),
                "end" => {
                    open.pop();
                }
                _ => {}
            }
            if out.len() > 4 << 20 {
                break;
            }
        }
        if !self.hostile {
            for _ in open {
                out.push_str("end\n");
            }
        }
        out
    }

    fn statement(&mut self, keyword: &str, items: &[Item]) -> String {
        let mut parts = Vec::new();
        let mut left = None;
        let compares = items.iter().any(|item| matches!(item, Item::Symbol("<" | ">")));
        self.items(keyword, items, &mut parts, &mut left, compares);
        for (name, defines) in std::mem::take(&mut self.pending) {
            match defines {
                Defines::Frame => self.frames.push(name),
                Defines::Vector => self.vectors.push(name),
                Defines::Value => self.values.push(name),
                Defines::Function(arity) => self.functions.push((name, arity)),
            }
        }
        parts.join(" ")
    }

    fn items(
        &mut self,
        keyword: &str,
        items: &[Item],
        parts: &mut Vec<String>,
        left: &mut Option<String>,
        compares: bool,
    ) {
        for item in items {
            match item {
                Item::Words(words) => parts.push((*self.rng.pick(words)).to_owned()),
                Item::Symbol(symbol) => parts.push((*symbol).to_owned()),
                Item::Optional(inner) => {
                    if self.rng.one_in(2) {
                        self.items(keyword, inner, parts, left, compares);
                    }
                }
                Item::Slot(slot, name) => {
                    let less = parts.iter().any(|p| p == "<");
                    let text = match (*name, left.as_deref()) {
                        // `<` and `>` compare numbers: the right side a little more, or less.
                        ("LEFT", _) if compares && !self.hostile => self.wrapped(Want::Number, 3),
                        ("RIGHT", Some(left)) if compares && !self.hostile => {
                            format!("{left} {} 1", if less { "+" } else { "-" })
                        }
                        _ => self.slot(keyword, *slot, name, left.as_deref()),
                    };
                    if *name == "LEFT" {
                        *left = Some(text.clone());
                    }
                    parts.push(text);
                }
            }
        }
    }

    fn slot(&mut self, keyword: &str, slot: Slot, name: &str, left: Option<&str>) -> String {
        match slot {
            Slot::Name => self.name(keyword, name),
            Slot::Text => self.text(),
            Slot::Sequence => {
                if self.hostile && self.rng.one_in(3) {
                    self.rng.pick(&["xxy", "xy", "abc", "XYZ", "zyxz"]).to_string()
                } else {
                    self.rng.pick(&SEQUENCES).to_string()
                }
            }
            Slot::Unit => {
                let units = quatlesson::data::Unit::ALL;
                let unit = units[self.rng.below(units.len())].0;
                if self.hostile && self.rng.one_in(4) { "furlongs".into() } else { unit.into() }
            }
            Slot::Color => {
                if self.hostile && self.rng.one_in(3) {
                    "teal".into()
                } else {
                    self.rng.pick(&Color::ALL).name().into()
                }
            }
            Slot::Atom => {
                let want = want_of(name);
                let value = self.value(want, 2);
                if value.starts_with('(') || !value.contains(|c: char| c.is_whitespace() || "+-*/^".contains(c)) {
                    value
                } else {
                    format!("({value})")
                }
            }
            Slot::Signature => {
                let function = self.fresh();
                let arity = 1 + self.rng.below(3);
                let parameters: Vec<String> = (0..arity).map(|_| self.fresh()).collect();
                self.pending.push((function.clone(), Defines::Function(arity)));
                format!("{function}({})", parameters.join(", "))
            }
            Slot::Expression => match (name, left) {
                // The right side of an `expect` is mostly the left side again, so the check
                // holds and the lesson goes on to be recorded.
                ("RIGHT", Some(left)) if !self.hostile && !self.rng.one_in(10) => left.to_owned(),
                _ => self.value(want_of(name), 4),
            },
        }
    }

    fn fresh(&mut self) -> String {
        self.made += 1;
        format!("n{}", self.made)
    }

    fn name(&mut self, keyword: &str, slot: &str) -> String {
        if self.hostile && self.rng.one_in(3) {
            return match self.rng.below(6) {
                0 => "x".into(),
                1 => "pi".into(),
                2 => "frames".into(),
                3 => "a".repeat(10_000),
                4 => self.fresh(), // never defined
                _ => self.frames.first().cloned().unwrap_or_else(|| "body".into()),
            };
        }
        let defines = match keyword {
            "frame" | "drift" => Some(Defines::Frame),
            "vector" | "map" => Some(Defines::Vector),
            "let" | "symbol" | "expand" => Some(Defines::Value),
            _ => None,
        };
        match (slot, defines) {
            ("NAME", Some(defines)) => {
                let name = self.fresh();
                self.pending.push((name.clone(), defines));
                name
            }
            // A frame or a vector hidden is not moved again: it leaves the ones statements pick.
            // A frame that holds something still shown is an error, as it should be.
            ("NAME", _) if keyword == "hide" && !self.hostile && self.frames.len() > 1 && self.rng.one_in(4) => {
                let k = self.rng.below(self.frames.len());
                self.frames.remove(k)
            }
            ("NAME", _) if keyword == "hide" && !self.hostile && !self.vectors.is_empty() => {
                let k = self.rng.below(self.vectors.len());
                self.vectors.remove(k)
            }
            // A point of the plane, kept for `multiply` alone.
            ("TARGET", _) if keyword == "multiply" && !self.hostile => "p0".into(),
            ("NAME", _) if keyword == "set" && !self.values.is_empty() => self.rng.pick(&self.values).clone(),
            ("TARGET", _) if !self.vectors.is_empty() && self.rng.one_in(2) => self.rng.pick(&self.vectors).clone(),
            _ if !self.frames.is_empty() => self.rng.pick(&self.frames).clone(),
            _ => self.fresh(),
        }
    }

    fn text(&mut self) -> String {
        match self.rng.below(8) {
            0 => format!("\"{}\"", "word ".repeat(self.rng.below(20_000))),
            1 => format!("\"\"\"\n  # A block\n  with {{{{ {} }}}} in it\n  \"\"\"", self.value(Want::Any, 3)),
            2 => format!(
                "\"a value: {{{{ {} }}}}, and another: {{{{ {} }}}}\"",
                self.value(Want::Any, 3),
                self.value(Want::Angle, 2)
            ),
            3 if self.hostile => {
                self.rng.pick(&["\"never closed", "\"bad \\q escape\"", "\"{{ open", "\"\"\"open"]).to_string()
            }
            4 => "\"| a | b |\\n|---|---|\\n| 1 | 2 |\"".into(),
            _ => "\"Some **markdown** with `code` and a list:\\n\\n- one\\n- two\"".into(),
        }
    }

    /// An expression that is, mostly, of the kind wanted; `depth` bounds the nesting.
    fn value(&mut self, want: Want, depth: usize) -> String {
        let want = if self.hostile && self.rng.one_in(3) { Want::Any } else { want };
        // In a hostile lesson, now and then a shape at or past the limits.
        if self.hostile && self.rng.one_in(20) {
            return self.hostile_shape(want);
        }
        let depth = depth.saturating_sub(1);
        let deeper = depth > 0;
        match want {
            Want::Count => (1 + self.rng.below(90)).to_string(),
            Want::Tolerance => self.rng.pick(&["1e-9", "1e-6", "0.5", "1"]).to_string(),
            // Conditions that any answer a condition can judge meets, and, in a hostile lesson,
            // conditions of any values at all.
            Want::Condition if self.hostile => {
                let answer =
                    self.rng.pick(&["answer", "norm(answer)", "rotate(answer, (1, 0, 0))", "answer.w", "-answer"]);
                let left = if self.rng.one_in(2) { answer.to_string() } else { self.value(Want::Any, depth) };
                format!("{left} {} {}", self.rng.pick(&["=", "<", ">"]), self.value(Want::Any, depth))
            }
            Want::Condition => self
                .rng
                .pick(&[
                    "answer = answer",
                    "-(-answer) = answer",
                    "answer + answer = 2 * answer",
                    "answer / 1 - answer = 0 * answer",
                ])
                .to_string(),
            Want::Number => match self.rng.below(10) {
                0 if deeper => format!("norm({})", self.wrapped(Want::Vector, depth)),
                1 if deeper => {
                    format!("dot({}, {})", self.wrapped(Want::Vector, depth), self.wrapped(Want::Vector, depth))
                }
                2 if deeper => format!("scalar({})", self.wrapped(Want::UnitQuat, depth)),
                3 if deeper => format!("cos({})", self.wrapped(Want::Angle, depth)),
                4 if deeper => format!("sqrt(2) / 2 + {}", self.wrapped(Want::Number, depth)),
                _ => self.number(depth),
            },
            Want::Angle => match self.rng.below(8) {
                0 if deeper => format!("{} * 2", self.wrapped(Want::Angle, depth)),
                1 => format!("({}) rad", self.number(depth)),
                2 if deeper => {
                    format!("angle({}, {})", self.wrapped(Want::UnitQuat, depth), self.wrapped(Want::UnitQuat, depth))
                }
                3 if deeper => format!("{} - {}", self.wrapped(Want::Angle, depth), self.wrapped(Want::Angle, depth)),
                _ => format!("{}deg", self.rng.below(721) as i64 - 360),
            },
            Want::Vector => match self.rng.below(10) {
                0 => self.rng.pick(&["x", "y", "z"]).to_string(),
                1 if !self.vectors.is_empty() => self.rng.pick(&self.vectors).clone(),
                2 if deeper => {
                    format!("cross({}, {}) + x", self.wrapped(Want::Vector, depth), self.wrapped(Want::Vector, depth))
                }
                3 if deeper => {
                    format!("rotate({}, {})", self.wrapped(Want::UnitQuat, depth), self.wrapped(Want::Vector, depth))
                }
                4 if deeper => {
                    format!("rodrigues(z, {}, {})", self.wrapped(Want::Angle, depth), self.wrapped(Want::Vector, depth))
                }
                5 if deeper => format!("vec({}) + y", self.wrapped(Want::UnitQuat, depth)),
                6 if deeper => {
                    format!("matrix({}) {}", self.wrapped(Want::UnitQuat, depth), self.wrapped(Want::Vector, depth))
                }
                _ => format!("({}, {}, {})", self.small(), self.small(), 1.0 + self.rng.between(0.1, 2.0)),
            },
            Want::UnitQuat => match self.rng.below(10) {
                0 | 1 if !self.frames.is_empty() => self.rng.pick(&self.frames).clone(),
                2 => {
                    let order = *self.rng.pick(&["extrinsic", "intrinsic"]);
                    let sequence = *self.rng.pick(&SEQUENCES);
                    let (a, b, c) = (
                        self.wrapped(Want::Angle, depth),
                        self.wrapped(Want::Angle, depth),
                        self.wrapped(Want::Angle, depth),
                    );
                    format!("euler({order}, {sequence}, {a}, {b}, {c})")
                }
                3 if deeper => {
                    format!("{} {}", self.wrapped(Want::UnitQuat, depth), self.wrapped(Want::UnitQuat, depth))
                }
                4 => format!(
                    "normalize(({}, {}, {}, {}))",
                    1.0 + self.rng.between(0.1, 1.0),
                    self.small(),
                    self.small(),
                    self.small()
                ),
                5 if deeper => format!(
                    "{}({}, {}, 0.{})",
                    self.rng.pick(&["slerp", "nlerp"]),
                    self.wrapped(Want::UnitQuat, depth),
                    self.wrapped(Want::UnitQuat, depth),
                    self.rng.below(10)
                ),
                6 if deeper => format!("{}({})", self.rng.pick(&["conj", "inv"]), self.wrapped(Want::UnitQuat, depth)),
                7 => format!("exp({} {})", self.rng.pick(&["i", "j", "k"]), self.wrapped(Want::Angle, depth)),
                _ => format!("q({}, {})", self.wrapped(Want::Vector, depth), self.wrapped(Want::Angle, depth)),
            },
            Want::Complex => format!("{} exp(i {})", 1 + self.rng.below(3), self.wrapped(Want::Angle, depth)),
            Want::Angles => match self.rng.below(3) {
                0 if deeper => {
                    let (order, sequence) = (*self.rng.pick(&["extrinsic", "intrinsic"]), *self.rng.pick(&SEQUENCES));
                    format!("euler_angles({}, {order}, {sequence})", self.wrapped(Want::UnitQuat, depth))
                }
                _ => format!(
                    "({}, {}, {})",
                    self.wrapped(Want::Angle, depth),
                    self.wrapped(Want::Angle, depth),
                    self.wrapped(Want::Angle, depth)
                ),
            },
            Want::Any if self.hostile => self.any(depth),
            Want::Any => {
                let want = *self.rng.pick(&[Want::Vector, Want::UnitQuat, Want::Angle, Want::Number, Want::Angles]);
                self.value(want, depth + 1)
            }
        }
    }

    /// `value`, in parentheses if it is more than one term, to be embedded in a larger one.
    fn wrapped(&mut self, want: Want, depth: usize) -> String {
        let text = self.value(want, depth);
        let call = text.ends_with(')') && text.find('(').is_some_and(|i| i > 0 && !text[..i].contains(' '));
        let simple = !text.starts_with('-') && (!text.contains(' ') || call);
        if simple { text } else { format!("({text})") }
    }

    fn small(&mut self) -> String {
        format!("{}", (self.rng.between(-3.0, 3.0) * 100.0).round() / 100.0)
    }

    fn number(&mut self, depth: usize) -> String {
        match self.rng.below(8) {
            0 if self.hostile => self.rng.pick(&["0", "1e308", "1e-308", "-0", "1e999", "2_000_000"]).to_string(),
            1 if depth > 0 => format!("{} + {}", self.number(depth - 1), self.number(depth - 1)),
            2 => self.rng.pick(&["0.5", "pi / 4", "1e-3", "2"]).to_string(),
            _ => self.small(),
        }
    }

    /// Any expression: every function, with the arity it takes or (hostile) another.
    fn any(&mut self, depth: usize) -> String {
        if depth == 0 {
            return match self.rng.below(4) {
                0 => self.number(0),
                1 => self.rng.pick(&["x", "y", "z", "i", "j", "k", "pi", "tau"]).to_string(),
                2 if !self.frames.is_empty() => self.rng.pick(&self.frames).clone(),
                _ => format!("{}deg", self.rng.below(360)),
            };
        }
        match self.rng.below(10) {
            0 if !self.functions.is_empty() => {
                let (function, arity) = self.rng.pick(&self.functions).clone();
                let arity = if self.hostile && self.rng.one_in(4) { self.rng.below(4) } else { arity };
                let args: Vec<String> = (0..arity).map(|_| self.any(depth - 1)).collect();
                format!("{function}({})", args.join(", "))
            }
            0..=3 => {
                let function = self.rng.pick(FUNCTIONS);
                let arity = if self.hostile && self.rng.one_in(4) {
                    self.rng.below(7)
                } else {
                    *self.rng.pick(&function.arity.counts_up_to(6))
                };
                let args: Vec<String> = (0..arity)
                    .map(|n| match (function.name, n) {
                        ("euler", 0) | ("euler_angles", 1) => self.rng.pick(&["extrinsic", "intrinsic"]).to_string(),
                        ("euler", 1) | ("euler_angles", 2) => self.rng.pick(&SEQUENCES).to_string(),
                        _ => self.any(depth - 1),
                    })
                    .collect();
                format!("{}({})", function.name, args.join(", "))
            }
            4 => format!("({}, {}, {})", self.any(depth - 1), self.any(depth - 1), self.any(depth - 1)),
            5 => format!("-{}", self.any(depth - 1)),
            6 => format!("{} ^ {}", self.any(depth - 1), self.rng.below(5)),
            7 => {
                format!("{} {} {}", self.any(depth - 1), self.rng.pick(&["+", "-", "*", "/", ""]), self.any(depth - 1))
            }
            8 => format!("({}) {}", self.any(depth - 1), self.rng.pick(&["deg", "rad", "°"])),
            _ => {
                let want = *self.rng.pick(&[Want::Vector, Want::UnitQuat, Want::Angle, Want::Number, Want::Angles]);
                self.value(want, depth)
            }
        }
    }

    /// A shape at or past the limits: a long flat chain, deep nesting, a wide tuple.
    fn hostile_shape(&mut self, want: Want) -> String {
        let length = [10, 1_000, 50_000][self.rng.below(3)];
        match self.rng.below(6) {
            0 => vec!["1"; length].join(" + "),
            1 => vec!["i"; length].join(" "),
            2 => format!("{}1{}", "(".repeat(60 + self.rng.below(10)), ")".repeat(60 + self.rng.below(10))),
            3 => format!("{}1", "-".repeat(60 + self.rng.below(10))),
            4 => format!("({})", vec!["1"; length].join(", ")),
            _ => match want {
                Want::Angle => vec!["1deg"; length].join(" + "),
                _ => vec!["2"; length.min(1_100)].join(" * "),
            },
        }
    }
}

#[test]
fn lessons_written_from_the_grammar_never_panic_or_hang() {
    let cases: usize = std::env::var("QUATLESSON_GRAMMAR_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(300);
    let seed: u64 = std::env::var("QUATLESSON_GRAMMAR_SEED").ok().and_then(|n| n.parse().ok()).unwrap_or(0x6a4a);
    let mut rng = Rng(seed | 1);
    let started = Instant::now();
    let (mut valid, mut slowest) = (0, Duration::ZERO);
    let mut failures = Vec::new();
    let watchdog = Watchdog::start();
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for case in 0..cases {
        let hostile = rng.one_in(4);
        let mut writer = Writer {
            rng: Rng(rng.next() | 1),
            hostile,
            frames: Vec::new(),
            vectors: Vec::new(),
            values: Vec::new(),
            functions: Vec::new(),
            made: 0,
            pending: Vec::new(),
        };
        let lesson = writer.lesson();
        if let Some(dir) = std::env::var_os("QUATLESSON_GRAMMAR_DUMP") {
            std::fs::write(std::path::Path::new(&dir).join(format!("{case}.lesson")), &lesson).unwrap();
        }
        watchdog.watch(format!("grammar-{seed}-{case}"), lesson.as_bytes());
        let began = Instant::now();
        let outcome = std::panic::catch_unwind(AssertUnwindSafe(|| exercise(lesson.as_bytes(), case % 5 == 0)));
        let took = began.elapsed();
        slowest = slowest.max(took);
        match outcome {
            Ok(true) => valid += 1,
            Ok(false) => {}
            Err(_) => {}
        }
        if outcome.is_err() {
            let dir = project_path("target/fuzz-failures");
            std::fs::create_dir_all(&dir).unwrap();
            let path = dir.join(format!("grammar-{seed}-{case}.lesson"));
            std::fs::write(&path, &lesson).unwrap();
            failures.push(format!("panicked: kept as {}", path.display()));
        }
    }
    std::panic::set_hook(hook);
    println!(
        "{cases} lessons from the grammar in {:.1} s, {valid} valid ({:.0}%), the slowest {:.0} ms",
        started.elapsed().as_secs_f64(),
        100.0 * valid as f64 / cases as f64,
        slowest.as_secs_f64() * 1e3
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // A generator whose lessons all fail would only test the parser.
    assert!(valid * 5 >= cases, "only {valid} of {cases} generated lessons were valid");
}

#[test]
fn every_form_of_every_statement_is_generated_and_reads() {
    // Every form, written with plain values, parses: the forms help shows are the grammar.
    for syntax in SYNTAXES {
        for form in syntax.forms {
            let mut writer = Writer {
                rng: Rng(7),
                hostile: false,
                frames: vec!["f".into()],
                vectors: vec!["v".into()],
                values: Vec::new(),
                functions: Vec::new(),
                made: 0,
                pending: Vec::new(),
            };
            let line = writer.statement(syntax.keyword, &form::read(form));
            let source = quatlesson::source::Source::new("form.lesson", &line);
            let (_, errors) = quatlesson::statements::parse(&source);
            assert!(errors.is_empty(), "{form}\n{line}\n{errors:?}");
        }
    }
}
