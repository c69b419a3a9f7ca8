use super::interpolate::Method;
use super::rotate::{Rotation, Space};
use super::*;
use crate::syntax::ast::ExprKind;
use crate::syntax::form::Item;

fn parse_ok(text: &str) -> Vec<StatementKind> {
    let (script, errors) = parse(&Source::new("t", text));
    assert_eq!(errors, []);
    script.statements.into_iter().map(|s| s.kind).collect()
}

fn errors(text: &str) -> Vec<ErrorKind> {
    parse(&Source::new("t", text)).1.into_iter().map(|e| *e.kind).collect()
}

#[test]
fn every_form_of_the_worked_example_issue_parses() {
    let text = r#"
lesson "Global X, then the new local Y, then the new local Z"
say "Markdown narration for the current step."
say """
A longer markdown block, kept as written.
"""
frame body                          # an orientation state
frame other = (0.5, 0.5, 0.5, 0.5)  # (w, x, y, z)
vector v = (0, 1, 0)
step "Rotate about global X by 90°"
rotate body global x 90deg
rotate body local y 90deg
rotate body local y 90deg right
rotate v global x 90deg
map body local z as z_world
slerp body to other frames 60
expect body = (0.5, 0.5, 0.5, 0.5)
expect z_world = (1, 0, 0) within 1e-12
expect body = (-0.5, -0.5, -0.5, -0.5) up to sign
rotate body global (1, 1, 0) pi/2 rad
rotate body global v -45deg
vector w = (1/2, sqrt(2)/2, -pi/4)
vector u = (cos(45deg), 0, 0)
"#;
    let statements = parse_ok(text);
    assert_eq!(statements.len(), 20);
    assert!(matches!(
        &statements[9],
        StatementKind::Rotate(rotate::Rotate { how: Rotation::Axis { space: Space::LocalRight, .. }, .. })
    ));
    assert!(matches!(&statements[15], StatementKind::Expect(expect::Expect { up_to_sign: true, .. })));
    assert!(matches!(
        &statements[12],
        StatementKind::Slerp(slerp::Slerp(interpolate::Interpolate { method: Method::Slerp, frames: Some(_), .. }))
    ));
    // `v -45deg` is the axis v and the angle -45°, not a difference.
    let StatementKind::Rotate(rotate::Rotate { how: Rotation::Axis { axis, angle, .. }, .. }) = &statements[17] else {
        panic!()
    };
    assert!(matches!(&axis.kind, ExprKind::Name(n) if n.text == "v"));
    assert!(matches!(angle.kind, ExprKind::Negate(_)));
}

#[test]
fn keywords_end_an_expression() {
    let statements = parse_ok("rotate v by q(x, 90deg) frames 30\nexpect a = b c within 1e-3");
    assert!(matches!(&statements[0], StatementKind::Rotate(rotate::Rotate { frames: Some(_), .. })));
    assert!(matches!(&statements[1], StatementKind::Expect(expect::Expect { tolerance: Some(_), .. })));
}

#[test]
fn the_words_that_end_an_expression_come_from_the_forms() {
    let words = stop_words();
    for word in ["at", "in", "color", "frames", "right", "within", "up", "hint", "steps", "every", "components"] {
        assert!(words.contains(&word), "{word} ends an expression: {words:?}");
    }
    // Function names never do, so `2 norm(v)` is a product.
    for function in crate::eval::functions::FUNCTIONS {
        assert!(!words.contains(&function.name), "{} is a function", function.name);
    }
}

#[test]
fn every_form_reads_and_names_its_keyword_first() {
    for syntax in SYNTAXES {
        for form in syntax.forms {
            let items = form::read(form);
            assert_eq!(items[0], Item::Words(vec![syntax.keyword]), "{form}");
        }
    }
}

#[test]
fn narration_placeholders_are_expressions() {
    let statements = parse_ok("say \"q is {{ q(x, 90deg) }} and {{1/2}}.\"");
    let StatementKind::Say(say::Say { narration }) = &statements[0] else { panic!() };
    assert_eq!(narration.pieces, ["q is ", " and ", "."]);
    assert_eq!(narration.values.len(), 2);
    assert_eq!(errors("say \"open {{ 1 \""), [ErrorKind::UnclosedPlaceholder]);
}

#[test]
fn unknown_statements_get_a_suggestion() {
    let found = errors("rotat body global x 90deg");
    assert!(
        matches!(&found[..], [ErrorKind::UnknownStatement { found, suggestion: Some(s), .. }] if found == "rotat" && s == "rotate"),
        "{found:?}"
    );
}

#[test]
fn every_bad_line_is_reported() {
    let found =
        errors("frame body\nrotate body globl x 90deg\nrotate body global x 90deg extra\nexpect body (1, 0, 0, 0)\n");
    assert_eq!(found.len(), 3, "{found:?}");
    assert!(matches!(&found[0], ErrorKind::Expected { suggestion: Some(s), .. } if s == "global"));
}

#[test]
fn a_bad_character_is_reported_once() {
    assert_eq!(errors("rotate body global x 90deg $"), [ErrorKind::UnexpectedCharacter('$')]);
}
