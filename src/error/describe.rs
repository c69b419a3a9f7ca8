//! Each error kind's words: the message, the label under the caret, the hint and the notes, in
//! one place.

use super::{Description, Earlier, ErrorKind, QUATERNION};
use crate::format::{magnitude, noun, precise, short, ticked};
use crate::value::{Kind, Operator, Value};

impl ErrorKind {
    /// The message, the label under the caret, the hint and the notes: each kind's words, in
    /// one place.
    #[must_use]
    #[expect(clippy::too_many_lines, reason = "one arm per kind, each the whole of its text")]
    pub fn describe(&self) -> Description {
        let did_you_mean = |s: &Option<String>| s.as_ref().map(|s| format!("did you mean `{s}`?"));
        let text =
            |message: String, label: &str| Description { message, label: label.into(), ..Description::default() };
        match self {
            Self::NotUtf8 => text("this byte is not UTF-8 text".into(), "not UTF-8"),
            Self::UnexpectedCharacter(c) => Description {
                help: match c {
                    '\t' => Some("use spaces, not tabs, inside a statement".into()),
                    '.' => Some("a component is written right after its value, with no space: `v.x`, `q.w`, `angles.2`".into()),
                    _ => None,
                },
                ..text(format!("unexpected character {}", describe_char(*c)), "not part of the lesson language")
            },
            Self::UnterminatedString => {
                text("this string has no closing `\"` on its line".into(), "this string is never closed")
            }
            Self::UnterminatedTextBlock => {
                text("this text block has no closing `\"\"\"`".into(), "this text block is never closed")
            }
            Self::UnknownEscape(c) => Description {
                help: Some("the escapes are `\\\"`, `\\\\`, `\\n` and `\\t`".into()),
                ..text(format!("unknown escape `\\{c}` in a string"), "not an escape")
            },
            Self::BadNumber(literal) => text(format!("`{literal}` is not a number"), "not a number"),
            Self::UnknownStatement { found, suggestion, statements } => Description {
                help: did_you_mean(suggestion).or_else(|| {
                    Some(format!("a line starts with one of {}", ticked(statements, ", ")))
                }),
                ..text(format!("unknown statement `{found}`"), "not a statement")
            },
            Self::Expected { expected, found, suggestion } => Description {
                help: did_you_mean(suggestion),
                ..text(format!("expected {expected}, found {found}"), &format!("expected {expected}"))
            },
            Self::UnclosedPlaceholder => Description {
                help: Some("a value in narration is written `{{ expression }}`".into()),
                ..text("this `{{` has no closing `}}`".into(), "never closed")
            },
            Self::BadNumberFormat { found } => Description {
                help: Some(format!(
                    "write `:eN` for scientific notation or `:fN` for N digits after the point, N up to {}: `{{{{ x :e3 }}}}`",
                    crate::format::NumberFormat::MAX_DIGITS
                )),
                ..text(format!("`{found}` is not a number format"), "not a number format")
            },
            Self::TooDeep { limit } => {
                text(format!("this expression is nested more than {limit} levels deep"), &format!("{limit} levels deep here"))
            }
            Self::UnknownName { name, wanted, suggestion } => Description {
                help: did_you_mean(suggestion),
                ..text(format!("unknown {wanted} `{name}`"), &format!("no {wanted} has this name"))
            },
            Self::UnknownColor { name, suggestion } => {
                Description { help: did_you_mean(suggestion), ..text(format!("unknown colour `{name}`"), "not a colour") }
            }
            Self::WrongKind { name, found, wanted } => {
                text(format!("`{name}` is a {found}, not a {wanted}"), &format!("a {found}, not a {wanted}"))
            }
            Self::Duplicate { name, first } => Description {
                earlier: Some(Earlier { span: *first, label: "first defined here" }),
                help: Some(format!(
                    "choose another name; a name is defined once (a `let` takes a new value with `set {name} = …`, a frame or vector changes by a motion)"
                )),
                ..text(format!("`{name}` is already defined"), "defined again")
            },
            Self::ReservedName { name, meaning } => Description {
                help: Some("choose another name, such as `v` or `body`".into()),
                ..text(
                    format!("`{name}` is the name of {meaning} and cannot name anything else"),
                    &format!("already {meaning}"),
                )
            },
            Self::SecondView { first } => Description {
                help: Some("a lesson is seen from one place; keep the view that serves every step".into()),
                earlier: Some(Earlier { span: *first, label: "first view here" }),
                ..text("the lesson already has a view".into(), "second view")
            },
            Self::NoViewDirection => Description {
                help: Some("give the direction the class looks from, such as `view from (1, -1.6, 0.9)`".into()),
                ..text("(0, 0, 0) is no direction to look from".into(), "no direction")
            },
            Self::SecondTitle { first } => Description {
                earlier: Some(Earlier { span: *first, label: "first title here" }),
                ..text("the lesson already has a title".into(), "second title")
            },
            Self::UnknownFunction { name, suggestion, functions } => Description {
                help: Some({
                    let all = ticked(functions, ", ");
                    match did_you_mean(suggestion) {
                        Some(hint) => format!("{hint} The functions are {all}"),
                        None => format!("the functions are {all}"),
                    }
                }),
                ..text(format!("unknown function `{name}`"), "no function has this name")
            },
            Self::BuiltinFunctionName { name } => Description {
                help: Some("choose another name for the lesson's own function".into()),
                ..text(format!("`{name}` is a function of the language and cannot be defined again"), "already a function")
            },
            Self::CallsItself { name } => Description {
                help: Some(
                    "a function of the lesson may call those defined before it, not itself; repeat a step with `repeat` and `set`".into(),
                ),
                ..text(format!("`{name}` calls itself"), "the function being defined")
            },
            Self::DefinitionTooLarge { terms, max } => Description {
                help: Some("a call evaluates its body with the bodies of the functions it calls: call them fewer times, or store a result with `let`".into()),
                ..text(format!("one call of this function would evaluate {terms} terms, more than {max}"), "too many terms for one call")
            },
            Self::DefinitionTooDeep { max } => Description {
                help: Some("define fewer layers of functions calling functions".into()),
                ..text(format!("functions call functions more than {max} deep here"), "calls nested too deep")
            },
            Self::DefinitionArguments { name, parameters, found, definition } => {
                let count = parameters.len();
                Description {
                    earlier: Some(Earlier { span: *definition, label: "defined here" }),
                    help: Some(format!("write it `{name}({})`", parameters.join(", "))),
                    ..text(
                        format!("`{name}` takes {}, found {found}", crate::format::count(count, "argument", "arguments")),
                        &format!("takes {count}, not {found}"),
                    )
                }
            }
            Self::InDefinition { call, through, inner } => {
                let mut description = inner.describe();
                let called = match through.as_slice() {
                    [only] => format!("in `{only}`, called from this line"),
                    [first, rest @ ..] => {
                        format!("in {}, called by `{first}`, called from this line", ticked(rest, ", called by "))
                    }
                    [] => "in a function of the lesson".into(),
                };
                if let ErrorKind::UnknownConstant { suggestion: None, later: None, glued: None, .. } = **inner {
                    description.help = Some(
                        "a function's body sees its parameters and the lesson's names, not a caller's `t` or counter: pass it as a parameter, `define f(…, t) = …`".into(),
                    );
                }
                if description.earlier.is_none() {
                    description.earlier = Some(Earlier { span: *call, label: "in this call" });
                    description.notes.insert(0, called);
                } else {
                    description.notes.insert(0, called.replace(", called from this line", ""));
                }
                description
            }
            Self::MovesInTogether { name, statement } => Description {
                help: Some(format!(
                    "write the `{statement}` after the `together`, when `{name}` has moved, or give `{name}`'s motion as a formula of `t` in it"
                )),
                notes: vec![format!(
                    "in a `together` the motions are laid out one line after another, so `{name}` would be read as it is before or after its own motion, not as it moves beside this one"
                )],
                ..text(format!("in a `together`, `{statement}` cannot read `{name}`, which may move beside it"), "may move alongside")
            },
            Self::UnitEndedExpression { unit, found } => Description {
                help: Some(format!(
                    "a unit written after a space applies to the whole expression before it, and ends it: to go on, bracket it, `(… {unit}) - …`"
                )),
                ..text(format!("expected the end of the line, found {found}"), &format!("the expression ended at `{unit}`"))
            },
            Self::NotAnExpressionPlot { name } => Description {
                help: Some(format!("name a plot with `plot EXPRESSION as {name}` before this line")),
                ..text(format!("no `plot … as {name}` plots a series by this name"), "not a plot's name")
            },
            Self::PoseAndAt => Description {
                help: Some("leave out `at`, or give the frame the pose's orientation alone, `= POSE.orientation at (x, y, z)`".into()),
                ..text("a frame given a pose has its position from it".into(), "a second position")
            },
            Self::TooManyParameters { max } => Description {
                help: Some("pass a vector or a quaternion where several numbers go together".into()),
                ..text(format!("a function takes at most {max} parameters"), "one parameter too many")
            },
            Self::BrokenFunction { name, definition } => Description {
                earlier: Some(Earlier { span: *definition, label: "defined here, with an error" }),
                help: Some("fix the error in its definition first".into()),
                ..text(format!("`{name}` cannot be called: its definition has an error"), "its definition has an error")
            },
            Self::FunctionAsValue { name } => Description {
                help: Some(format!("call it with its arguments, `{name}(…)`")),
                ..text(format!("`{name}` is a function of the lesson, not a value"), "a function, not called")
            },
            Self::UnknownConstant { name, suggestion, glued, later } => Description {
                earlier: later.map(|span| Earlier { span, label: "defined here, later" }),
                help: match (later, glued) {
                    (Some(_), _) => Some(format!("`{name}` is defined after this line: move its definition before it")),
                    (None, Some((a, b))) => Some(format!("for the product of `{a}` and `{b}`, write `{a} {b}` or `{a} * {b}`")),
                    (None, None) => did_you_mean(suggestion).or_else(|| {
                        Some("define it before this line, with `let`, `symbol`, `frame` or `vector`".into())
                    }),
                },
                ..text(format!("unknown name `{name}`"), "not defined")
            },
            Self::UnitOverSum { unit, term } => Description {
                help: Some(format!(
                    "a unit written after a space applies to the whole expression before it; for the last term alone, bracket it: `({term} {unit})`"
                )),
                ..text("cannot add or subtract an angle and a number".into(), &format!("`{unit}` applies to all of this"))
            },
            Self::ArgumentCount { function, takes, short, plural: many, forms, found } => {
                let counts = takes;
                let last = if *many { 2 } else { 1 };
                Description {
                    help: Some(format!("write it {}", ticked(forms.iter(), " or "))),
                    ..text(
                        format!("`{function}` takes {counts} {}, found {found}", noun(last, "argument", "arguments")),
                        &format!("takes {short}, not {found}"),
                    )
                }
            }
            Self::Incompatible { op, left, right } => {
                let message = match op {
                    Operator::Pow => format!("cannot raise {} to the power of {}", left.article(), right.article()),
                    _ if left == right => format!("cannot {} two {}", op.verb(), left.plural()),
                    _ => format!("cannot {} {} and {}", op.verb(), left.article(), right.article()),
                };
                let label = if matches!((left, right), (Kind::Angle, Kind::Number) | (Kind::Number, Kind::Angle)) {
                    "units do not match".to_owned()
                } else {
                    format!("{} and {} do not {}", left.article(), right.article(), op.verb())
                };
                text(message, &label)
            }
            Self::DotOf { left, right } => text(
                format!("cannot take the dot product of {} and {}", left.article(), right.article()),
                "not two vectors or two quaternions",
            ),
            Self::AngleOf { left, right } => text(
                format!(
                    "the angle is between two vectors or two orientations, not {} and {}",
                    left.article(),
                    right.article()
                ),
                "not two vectors or two orientations",
            ),
            Self::AngleWithoutUnit => Description {
                help: Some("write the unit after the number: `90deg`, `-45deg` or `pi/2 rad`".into()),
                ..text("this angle has no unit".into(), "needs `deg` or `rad`")
            },
            Self::UnitTwice => text("this angle already has a unit".into(), "second unit"),
            Self::UnexpectedAngle => Description {
                help: Some("remove the unit: here a plain number is wanted".into()),
                ..text("expected a plain number, found an angle".into(), "an angle")
            },
            Self::AngleTooLarge { max_deg } => {
                text(format!("an angle may be at most {max_deg}° (a thousand turns)"), &format!("more than {max_deg}°"))
            }
            Self::NotFinite(x) => text(format!("this evaluates to {x}, not a finite number"), "not finite"),
            Self::Type { expected, found } => Description {
                help: (*expected == QUATERNION && *found == Kind::Vector).then(|| {
                    "three numbers make a vector (x, y, z); a quaternion has four, scalar first: (w, x, y, z)".into()
                }),
                ..text(format!("expected {expected}, found {}", found.article()), &format!("expected {expected}"))
            },
            Self::NotComparable => text("`<` and `>` compare numbers or angles".into(), "not two numbers or two angles"),
            Self::BadSequence(found) => Description {
                help: Some(format!("use one of {}", crate::math::euler::SEQUENCES.join(", "))),
                ..text(format!("`{found}` is not an Euler axis sequence"), "not one of the twelve sequences")
            },
            Self::NotInPlane(name) => {
                text(format!("`{name}` is not in the XY plane, so it is not a complex number x + y i"), "has a z component")
            }
            Self::NotComplex => text(
                "a point of the plane is multiplied by a complex number a + b i, with no j or k part".into(),
                "has a j or k part",
            ),
            Self::DriftSteps { max, found } => text(
                format!("a drift composes a whole number of rotations from 1 to {max}, found {found}"),
                &format!("not a whole number from 1 to {max}"),
            ),
            Self::TupleLength { what, expected, found } => {
                text(format!("{what} needs {expected} numbers, found {found}"), &format!("expected {expected} numbers"))
            }
            Self::NotUnit { norm } => Description {
                help: Some("divide by the norm, or write exact values such as `sqrt(2)/2`".into()),
                ..text(
                    format!("a frame's quaternion must be unit, but this one has norm {}", short(*norm)),
                    &format!("norm {}, not 1", short(*norm)),
                )
            },
            Self::Axis(error) => text(error.to_string(), "no direction"),
            Self::NoAxis => Description {
                help: Some("the identity turns by 0° about every axis; compare `angle(q)` with 0deg first".into()),
                ..text("the identity rotation has no axis".into(), "turns by 0°")
            },
            Self::NotRotation { orthogonality, det } => Description {
                help: Some(if *orthogonality > crate::math::matrix::ROTATION_TOLERANCE {
                    format!(
                        "a rotation matrix has orthonormal columns and determinant 1; these columns are not orthonormal: transpose(M)·M differs from the identity by up to {}",
                        magnitude(*orthogonality)
                    )
                } else {
                    format!(
                        "a rotation matrix has orthonormal columns and determinant 1; these are orthonormal, but the determinant is {}, so the matrix is a mirror (a reflection), not a rotation",
                        crate::format::signed(*det)
                    )
                }),
                ..text("this matrix is not a rotation, so it has no quaternion".into(), "not a rotation")
            },
            Self::BadDuration(found) => text(
                format!("a time must be a finite number of seconds, more than 0, not {}", short(*found)),
                "not a time",
            ),
            Self::NoEntry { found, size } => {
                let all: Vec<String> = (1..=*size).map(|i| i.to_string()).collect();
                let (init, last) = all.split_at(all.len() - 1);
                let (init, last) = (init.join(", "), &last[0]);
                text(
                    format!("a {size}×{size} matrix's rows and columns are {init} and {last}, not {}", short(*found)),
                    &format!("not {init} or {last}"),
                )
            }
            Self::BadWeight(found) => {
                text(format!("a weight must be a finite number, 0 or more, not {}", short(*found)), "not a weight")
            }
            Self::NoMean => Description {
                help: Some("give at least one orientation a positive weight; orientations spread evenly, such as 1 and i (no turn, and a half turn about x), have no one mean".into()),
                ..text("these orientations have no mean: no weight, or no orientation nearer to all of them than another".into(), "no mean")
            },
            Self::NoComponent { kind, name, components } => Description {
                help: Some(if components.is_empty() {
                    match kind {
                        Kind::Matrix => "a matrix's entries are `entry(M, row, column)`, from 1".into(),
                        _ => format!("{} has no components", kind.article()),
                    }
                } else {
                    format!("{} has {}", kind.article(), ticked(components.iter().map(|c| format!(".{c}")), ", "))
                }),
                ..text(format!("{} has no component `{name}`", kind.article()), "no such component")
            },
            Self::NotPlotted { frame, what } => Description {
                help: Some(if *what == "error" {
                    format!("an error is plotted by `integrate {frame} … against EXACT`, and only after it")
                } else if *what == "tilt" {
                    format!("a tilt is plotted by `integrate {frame} with GYRO at TIME … fused with ACCEL gain K`, and only after it")
                } else {
                    format!("write `plot {frame} {what}` before the motions it should follow")
                }),
                ..text(format!("`{frame}`'s {what} is not plotted, or not yet"), "no such plot so far")
            },
            Self::NeverMoved(name) => text(format!("`{name}` has not moved yet: it swept no angle"), "never moved"),
            Self::NoJointAngle { frame } => Description {
                help: Some("turn it by an angle instead, `rotate FRAME local AXIS ANGLE`, or about another axis".into()),
                ..text(
                    format!("`{frame}` is tilted a half turn away from this axis, so it has no angle about it to turn to"),
                    "no angle about this axis",
                )
            },
            Self::LocalAxisOfVector(name) => Description {
                help: Some(
                    "rotate the vector about a global axis, or `map` a frame's local axis into a vector first".into(),
                ),
                ..text(format!("`{name}` is a vector: it has no local axes"), "a vector has no local axes")
            },
            Self::FrameCount { max, found } => text(
                format!("the number of frames must be a whole number from 1 to {max}, found {found}"),
                &format!("not a whole number from 1 to {max}"),
            ),
            Self::TooManyFrames { max } => {
                text(format!("the lesson asks for more than {max} animation frames in all"), "past the limit")
            }
            Self::NestedTogether { open } => Description {
                help: Some("end the first with `end` before starting another".into()),
                earlier: Some(Earlier { span: *open, label: "the first starts here" }),
                ..text("`together` inside `together`".into(), "already together")
            },
            Self::AlreadyHidden { what, name, hidden } => Description {
                help: Some("hide it once; it stays hidden from there on".into()),
                earlier: Some(Earlier { span: *hidden, label: "hidden here" }),
                ..text(format!("{what} `{name}` is already hidden"), "hidden already")
            },
            Self::HidesHolder { frame, held, held_span } => Description {
                help: Some(format!("hide {held} first: what is placed in `{frame}` goes where it goes")),
                earlier: Some(Earlier { span: *held_span, label: "placed in it here" }),
                ..text(format!("frame `{frame}` holds {held}, which is still shown"), "holds what is shown")
            },
            Self::NoPathsShown { what, name } => Description {
                help: Some(format!(
                    "only a motion of more than one frame traces a path, and `hide {name}` or an earlier `hide paths of {name}` takes it off the screen"
                )),
                ..text(format!("{what} `{name}` shows no traced path here to hide"), "no path shown")
            },
            Self::NoSuchLabel { written, shown } => Description {
                help: Some(if shown.is_empty() {
                    "no label is shown here".into()
                } else {
                    format!(
                        "write the words as their `label` does, quotes and placeholders too; shown here: {}",
                        shown.iter().take(5).map(String::as_str).collect::<Vec<_>>().join(", ")
                    )
                }),
                ..text(format!("no label {written} is shown here to hide"), "no such label shown")
            },
            Self::WorldAxesLate { first_step } => Description {
                help: Some("put `hide world axes` before the first `step`: the world's axes are drawn for the whole lesson or not at all, so that the camera and every label are placed once for them".into()),
                earlier: Some(Earlier { span: *first_step, label: "the first step begins here" }),
                ..text("the world's axes can only be hidden before the first step".into(), "inside a step")
            },
            Self::WorldAxesHiddenTwice { hidden } => Description {
                help: Some("hide them once, before the first step".into()),
                earlier: Some(Earlier { span: *hidden, label: "hidden here" }),
                ..text("the world's axes are already hidden".into(), "hidden already")
            },
            Self::MovesHidden { what, name, hidden } => Description {
                help: Some(format!("move `{name}` before its `hide`, or define a new {what} to move")),
                earlier: Some(Earlier { span: *hidden, label: "hidden here" }),
                ..text(format!("{what} `{name}` is hidden: a motion of it would show nothing"), "hidden earlier")
            },
            Self::EndWithoutTogether => Description {
                help: Some("`end` closes a `together` or a `repeat` block".into()),
                ..text("`end` without `together` or `repeat`".into(), "nothing to end")
            },
            Self::UnclosedTogether => Description {
                help: Some("write `end` after the last motion that plays at once".into()),
                ..text("this `together` has no `end`".into(), "never ended")
            },
            Self::StepInTogether { open } => Description {
                help: Some("end the motions with `end` before the next step".into()),
                earlier: Some(Earlier { span: *open, label: "together starts here" }),
                ..text("a step cannot start between `together` and `end`".into(), "inside together")
            },
            Self::RepeatCount { max, found } => text(
                format!("a `repeat` repeats a whole number of times from 0 to {max}, not {}", short(*found)),
                &format!("not a whole number from 0 to {max}"),
            ),
            Self::UnclosedRepeat => Description {
                help: Some("write `end` after the last statement to repeat".into()),
                ..text("this `repeat` has no `end`".into(), "never ended")
            },
            Self::DefinedInRepeat { name } => Description {
                help: Some(format!("define `{name}` before the `repeat`, and change it inside with `set {name} = …` (a `let`) or a motion (a frame or vector)")),
                ..text(format!("`{name}` is defined inside a `repeat`, and would be defined again the second time round"), "defined again each time round")
            },
            Self::TooManyEvaluations { max } => Description {
                help: Some("repeat fewer times, or fewer statements".into()),
                ..text(format!("the lesson carries out more than {max} statements, counting each time round a `repeat`"), "past the limit")
            },
            Self::TooMany { what, max } => text(format!("a lesson may have at most {max} {what}"), "past the limit"),
            Self::ExpansionTooLarge { max } => text(format!("this expansion has more than {max} terms"), "past the limit"),
            Self::TooManyFactors { max } => {
                text(format!("an `expand` writes out at most {max} factors"), "past the limit")
            }
            Self::ExpandDivisor => text("`expand` divides only by a nonzero number".into(), "not a nonzero number"),
            Self::ExpandPower { max } => {
                text(format!("`expand` raises only to a whole power from 0 to {max}"), &format!("not a whole number from 0 to {max}"))
            }
            Self::ExpandCoefficient => text(
                "`expand` multiplies quaternions with number or symbol coefficients".into(),
                "not a number or a symbol",
            ),
            Self::BadTolerance(found) => {
                text(format!("a tolerance must be a positive number, found {found}"), "not a positive number")
            }
            Self::ThroughoutWithoutMotion => Description {
                help: Some("`throughout` checks every frame of the motions of its step, or of the last step that moved, so it goes after them; a state is checked without `throughout`".into()),
                ..text("`throughout` has no motion to check: nothing has moved yet".into(), "no motion yet")
            },
            Self::ThroughoutInTogether { open } => Description {
                help: Some("put the check after the `end` of the motions it is about".into()),
                earlier: Some(Earlier { span: *open, label: "together starts here" }),
                ..text("`throughout` between `together` and `end`: these motions are not laid out yet".into(), "inside together")
            },
            Self::TooManyThroughout { max } => Description {
                help: Some("a `throughout` evaluates its check at every frame of the motion: check fewer frames (a shorter motion, or a step of its own), or a shorter expression".into()),
                ..text(
                    format!("the lesson's `throughout` checks would evaluate more than {max} terms in all, each check's terms once a frame"),
                    "one check too many",
                )
            },
            Self::NotThereYet { name } => Description {
                help: Some(format!("`throughout` looks at every frame of a step's motions; define `{name}` before them, or check it after a step of its own")),
                ..text(format!("`{name}` is not there yet when the motions `throughout` checks begin"), "not there yet")
            },
            Self::WholeMotionThroughout { function } => Description {
                help: Some(format!("`{function}` already covers the whole motion: check it without `throughout`")),
                ..text(format!("`{function}` sums up a whole motion, so it has no value at one frame of it"), "a whole motion")
            },
            Self::TrendWithoutThroughout => Description {
                help: Some("add `throughout`: `expect EXPR increasing throughout` compares every frame of the step's motions with the one before".into()),
                ..text("`increasing` and `decreasing` compare frame with frame, so they need `throughout`".into(), "needs throughout")
            },
            Self::NotInCondition { what } => Description {
                help: Some(format!(
                    "a lesson's page grades answers itself, so a condition may do to `answer` only this: `+ - * /`, `-`, `.w .x .y .z`, and {}; work the rest out with `let` before the `ask`",
                    crate::format::ticked(crate::model::condition::Function::ALL.iter().map(|f| f.name()), ", ")
                )),
                ..text(
                    if what.starts_with('`') {
                        format!("a condition cannot apply {what} to `answer`")
                    } else {
                        format!("a condition computes with numbers, angles, vectors and quaternions, not with {what}")
                    },
                    "not in a condition",
                )
            },
            Self::ConditionTooLong { limit } => Description {
                help: Some("work out what does not need the answer with `let` before the `ask`, and name it".into()),
                ..text(format!("this condition does more than {limit} operations on `answer`"), "too long")
            },
            Self::ConditionWithoutAnswer => Description {
                help: Some("name the student's answer as `answer`: `accept rotate(answer, a) = -a`".into()),
                ..text("this condition does not name `answer`, so it would accept every answer or none".into(), "no `answer` in it")
            },
            Self::ConditionOfKind(kind) => Description {
                help: Some("a condition judges an answer that is a number, an angle, a vector or a quaternion: ask for one of them".into()),
                ..text(format!("a condition cannot judge an answer that is {}", kind.article()), "its answer's kind")
            },
            Self::OwnAnswerRefused { answer, why } => Description {
                help: Some("the condition should accept the lesson's own answer: check its sides, or the answer".into()),
                ..text(format!("the lesson's own answer {} does not meet this condition: {why}", answer.short()), "refuses the lesson's answer")
            },
            Self::NotMonotone { name, trend, before, after, tolerance } => Description {
                notes: vec![format!("the frame before  {}", before.labelled()), format!("this frame        {}", after.labelled())],
                ..text(
                    format!(
                        "expectation failed: `{name}` is not {trend}: it goes the other way by more than {}",
                        match after {
                            Value::Angle(_) => format!("{}°", magnitude(tolerance.to_degrees())),
                            _ => magnitude(*tolerance),
                        }
                    ),
                    if *trend == "increasing" { "falls here" } else { "rises here" },
                )
            },
            Self::FailedAt { moment, failure } => {
                let inner = failure.describe();
                let time = moment.time.map_or_else(String::new, |t| format!(", t = {} s", magnitude(t)));
                let held = match moment.frame {
                    1 => String::new(),
                    2 => "frame 1 holds; ".into(),
                    n => format!("frames 1 to {} hold; ", n - 1),
                };
                let mut notes = vec![format!(
                    "{held}frame {}{time} of the {} of step {} is the first that does not",
                    moment.frame, moment.of, moment.step
                )];
                notes.extend(inner.notes);
                let message = inner.message.replacen(
                    "expectation failed:",
                    &format!("expectation failed at frame {} of step {}{time}:", moment.frame, moment.step),
                    1,
                );
                Description { message, notes, ..inner }
            }
            Self::FollowJumps { frame, start } => Description {
                help: Some("`follow` moves the frame along the formula from t = 0, so the formula must start where the frame is: set the frame there first, or change the formula".into()),
                notes: vec![format!("the frame      {}", frame.labelled()), format!("formula at t=0 {}", start.labelled())],
                ..text("the formula does not start where the frame is".into(), "would jump")
            },
            Self::Data(error) => {
                use crate::data::DataError as D;
                let (label, help) = match error {
                    D::Unreadable { .. } => ("cannot be read", Some("the path is relative to the lesson's folder; copy the file there, e.g. into `data/` beside the lesson".to_owned())),
                    D::Outside { .. } => ("outside the lesson's folder", Some("copy the file into the lesson's folder, e.g. into `data/` beside it: a lesson never reads elsewhere, so a shared folder of lessons cannot read a key or a password".to_owned())),
                    D::TooLarge { .. } => ("too large", Some("keep the rows and columns the lesson uses, or every n-th row".to_owned())),
                    D::Empty { .. } => ("no samples", None),
                    D::NoColumn { .. } => ("no such column", Some("columns are counted from 1, as the header lists them".to_owned())),
                    D::HeaderUnit { .. } => ("another unit", Some("give the column the unit its header names, or check that it is the column meant".to_owned())),
                    D::NoHeader { .. } => ("no header", Some("the first row names the columns, e.g. `Time (s),Gyroscope X (deg/s),…`".to_owned())),
                    D::RowLength { .. } => ("a row of another length", None),
                    D::NotNumber { .. } => ("not a number", Some("every cell of the columns the lesson reads must be a finite number: no text, NaN or infinity".to_owned())),
                    D::TimeBackwards { .. } => ("time does not go on", Some("sort the rows by time, and drop repeated rows".to_owned())),
                    D::Malformed { .. } => ("cannot be read as CSV", None),
                };
                Description { help, ..text(error.to_string(), label) }
            }
            Self::ColumnWidth { found } => Description {
                help: Some("a vector is three columns side by side, `columns 2 to 4`; a time is one column".into()),
                ..text(format!("a column is one number or a vector of three, not {found}"), "not 1 or 3 columns")
            },
            Self::ColumnNumber(found) => text(format!("columns are numbered from 1, as the header lists them, not {}", short(*found)), "not a column"),
            Self::UnknownDataUnit { found, units } => Description {
                help: Some(format!("the units are {}", ticked(units, ", "))),
                ..text(format!("`{found}` is not a unit a column can be in"), "not a unit")
            },
            Self::NoColumnNamed { table, name, columns } => Description {
                help: Some(format!("`{table}` has {}", columns.iter().map(|c| format!("`{table}.{c}`")).collect::<Vec<_>>().join(", "))),
                ..text(format!("the table `{table}` has no column `{name}`"), "no such column")
            },
            Self::TableAsValue { name, columns } => Description {
                help: Some(format!("a table's columns are its values: {}", columns.iter().map(|c| format!("`{name}.{c}`")).collect::<Vec<_>>().join(", "))),
                ..text(format!("`{name}` is a table, not a value"), "a table")
            },
            Self::SampleIndex { found, rows } => text(
                format!("the rows are numbered from 1 to {rows}, not {}", short(*found)),
                "no such row",
            ),
            Self::BadGain(found) => text(format!("a filter's gain is a finite number, 0 or more, in 1/s, not {}", short(*found)), "not a gain"),
            Self::FusedInWorld => Description {
                help: Some("write `in body`: a gyroscope and an accelerometer strapped to a body measure in its axes".into()),
                ..text("`fused with` corrects a gyroscope's body-axis readings; these are in the world's axes".into(), "in world")
            },
            Self::TooFewSamples => text("a table of one row has no step to integrate: it needs two samples at least".into(), "one sample"),
            Self::NotAColumn { wanted } => Description {
                help: Some("a table's columns are named by `data … with NAME = columns FIRST to LAST in UNIT`: a gyroscope in deg/s or rad/s, an accelerometer in g or m/s^2, times in s or ms".into()),
                ..text(format!("this is not {wanted}"), "not such a column")
            },
            Self::OtherTable => text("the columns of one `integrate` come from one table".into(), "another table"),
            Self::NoDirection { what, length } => Description {
                help: Some(format!(
                    "below a length of {} a {what}'s direction is rounding noise; check how it was computed (a difference of nearly equal values, say), or handle that case apart",
                    crate::format::precise(crate::math::MIN_AXIS_LENGTH)
                )),
                ..text(
                    format!(
                        "a {what} of length {} has no direction to normalise to",
                        if *length == 0.0 { "0".to_owned() } else { crate::format::precise(*length) }
                    ),
                    "no direction",
                )
            },
            Self::InequalityFailed { left, sign, right } => text(
                format!("expectation failed: {} {sign} {} does not hold", left.precise(), right.precise()),
                "does not hold",
            ),
            Self::ExpectFailed { name, expected, actual, max_difference, tolerance, up_to_sign, negative_matches } => {
                // An angle's values are written in degrees.
                let shown = if matches!(expected, Value::Angle(_) | Value::Angles(_)) {
                    max_difference.to_degrees()
                } else {
                    *max_difference
                };
                let mut notes = vec![
                    format!("expected   {}", expected.labelled_showing(shown)),
                    format!("actual     {}", actual.labelled_showing(shown)),
                    format!("difference {}", difference_text(&actual.minus(expected))),
                ];
                if *up_to_sign {
                    notes.push("the sign was free: this is the nearer of the two".into());
                }
                // An angle's difference in the degrees its notes are written in.
                let amount = |x: f64| match expected {
                    Value::Angle(_) => format!("{}°", magnitude(x.to_degrees())),
                    _ => magnitude(x),
                };
                Description {
                    help: negative_matches.then(|| {
                        "the negative of the expected value matches: −q is the same rotation as q, so add `up to sign` if either will do"
                            .into()
                    }),
                    notes,
                    ..text(
                        format!("expectation failed: `{name}` differs from the expected value by {}", amount(*max_difference)),
                        &format!("not within {}", amount(*tolerance)),
                    )
                }
            }
        }
    }
}

/// A difference written as a value of its kind: angles in degrees, a matrix as its nine
/// components row by row.
fn difference_text(difference: &Value) -> String {
    match difference {
        Value::Matrix(_) | Value::Matrix4(_) => {
            let components: Vec<String> = difference.components().into_iter().map(precise).collect();
            format!("{} = ({})", difference.label(), components.join(", "))
        }
        // A small difference in scientific notation, not rounded away to zeros.
        other => match other.label() {
            "" => other.precise(),
            label => format!("{label} = {}", other.precise()),
        },
    }
}

fn describe_char(c: char) -> String {
    match c {
        '\0' => "NUL byte (U+0000)".into(),
        '\t' => "tab".into(),
        c if c.is_control() || c.is_whitespace() => format!("U+{:04X}", u32::from(c)),
        c => format!("`{c}`"),
    }
}
