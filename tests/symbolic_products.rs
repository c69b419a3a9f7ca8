//! `expand` against the numeric product: the same lesson computes a product both ways.

use proptest::prelude::*;
use quatlesson::source::Source;

fn lesson(p: [f64; 4], q: [f64; 4]) -> String {
    let names = ["a", "b", "c", "d", "e", "f", "g", "h"];
    let mut text = String::new();
    for (name, value) in names.iter().zip(p.iter().chain(&q)) {
        text.push_str(&format!("symbol {name} = {value:e}\n"));
    }
    text.push_str("expand (a + b i + c j + d k)(e + f i + g j + h k) components as symbolic\n");
    text.push_str("let numeric = (a, b, c, d) * (e, f, g, h)\n");
    text.push_str("expect symbolic = numeric within 1e-9\n");
    text
}

proptest! {
    #[test]
    fn the_symbolic_product_is_the_hamilton_product(
        p in proptest::array::uniform4(-3.0..3.0f64),
        q in proptest::array::uniform4(-3.0..3.0f64),
    ) {
        let text = lesson(p, q);
        if let Err(errors) = quatlesson::compile(&Source::new("product.lesson", &text)) {
            panic!("{}\n{text}", errors.render(false));
        }
    }
}

#[test]
fn the_notes_sandwich_expands_to_k() {
    let text = "symbol a = sqrt(2)/2\nsymbol b = sqrt(2)/2\nexpand (a + b i) j (a - b i) as r\nexpect r = k\n";
    let lesson = quatlesson::compile(&Source::new("note.lesson", text)).unwrap();
    let narration = &lesson.steps[0].narration;
    for line in [
        "- b i · j = b (ij) = b k, using ij = k",
        "- a j · (−b i) = −ab (ji) = −ab (−k) = ab k, using ji = −k",
        "- b k · (−b i) = −b² (ki) = −b² j, using ki = j",
        "Collecting like terms: **(a² − b²) j + 2ab k**",
        "a² − b² = 0, 2ab = 1, so the product is **k**.",
    ] {
        assert!(narration.contains(line), "missing {line:?} in\n{narration}");
    }
}
