//! The pages of the site, its style sheet and its one script.

use std::fmt::Write as _;

use pulldown_cmark::{Event, HeadingLevel, Options, Parser, Tag, TagEnd};
use pulldown_cmark_escape::escape_html;

use super::course::{CONTENT_SECURITY_POLICY, CourseLesson, PAGE_RECORDINGS, SiteOptions, viewer_dir};
use crate::format::count;

/// Text, escaped for HTML.
fn escaped(text: &str) -> String {
    let mut out = String::new();
    let _ = escape_html(&mut out, text);
    out
}

/// The start of every page, up to its `<body>`: `base` leads back to the site's root. The page
/// carries its Content-Security-Policy itself, for a host that sends none.
fn head(title: &str, base: &str) -> String {
    format!(
        "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <meta http-equiv=\"Content-Security-Policy\" content=\"{CONTENT_SECURITY_POLICY}\">\n\
         <title>{}</title>\n<link rel=\"stylesheet\" href=\"{base}site.css\">\n\
         <link rel=\"icon\" href=\"{base}favicon.ico\">\n</head>\n",
        escaped(title)
    )
}

/// A lesson's file stem as it goes in a URL: percent-encoded, so that no name (`a?b`, `#1`,
/// `%25`, `javascript:x`) can change what the link means.
pub(crate) fn url_stem(stem: &str) -> String {
    /// Everything but the unreserved characters of RFC 3986.
    const SET: &percent_encoding::AsciiSet =
        &percent_encoding::NON_ALPHANUMERIC.remove(b'-').remove(b'.').remove(b'_').remove(b'~');
    percent_encoding::utf8_percent_encode(stem, SET).to_string()
}

/// A URL as a browser reads it: without the spaces and controls around it and the tabs and
/// line breaks in it.
fn as_browser_reads(url: &str) -> String {
    url.trim_matches(|c: char| c <= ' ').chars().filter(|c| !matches!(c, '\t' | '\n' | '\r')).collect()
}

/// The scheme a URL names, in lower case, if it names one (`javascript:`, `HTTPS:`).
fn scheme(url: &str) -> Option<String> {
    let url = as_browser_reads(url);
    let (before, _) = url.split_once(':')?;
    let mut chars = before.chars();
    let first = chars.next()?;
    let is_scheme = first.is_ascii_alphabetic() && chars.all(|c| c.is_ascii_alphanumeric() || "+-.".contains(c));
    is_scheme.then(|| before.to_ascii_lowercase())
}

/// Whether narration may link to `url`: a page on the web, a mail address, or a path relative
/// to the page. `javascript:`, `data:`, `vbscript:` and every other scheme are shown as text.
fn safe_link(url: &str) -> bool {
    scheme(url).is_none_or(|s| matches!(s.as_str(), "http" | "https" | "mailto"))
}

/// Whether narration may show the image at `url`: only one of the site's own, by a relative
/// path; any other is shown as its text.
fn safe_image(url: &str) -> bool {
    let url = as_browser_reads(url);
    scheme(&url).is_none() && !url.starts_with("//") && !url.starts_with("/\\") && !url.starts_with("\\")
}

/// A lesson's number: the digits its file name starts with, or its place in the course.
fn number(lesson: &CourseLesson, index: usize) -> String {
    let digits: String = lesson.stem.chars().take_while(char::is_ascii_digit).collect();
    if digits.is_empty() { format!("{:02}", index + 1) } else { digits }
}

/// Markdown as HTML, its headings one level down (the page has its own `<h1>`).
pub(crate) fn markdown(text: &str) -> String {
    let deeper = |level: HeadingLevel| match level {
        HeadingLevel::H1 => HeadingLevel::H2,
        HeadingLevel::H2 => HeadingLevel::H3,
        HeadingLevel::H3 => HeadingLevel::H4,
        HeadingLevel::H4 => HeadingLevel::H5,
        _ => HeadingLevel::H6,
    };
    // Whether each link or image open is kept; one left out is shown as its text.
    let mut kept: Vec<bool> = Vec::new();
    let events = Parser::new_ext(text, Options::ENABLE_TABLES).filter_map(|event| match event {
        Event::Start(Tag::Heading { level, id, classes, attrs }) => {
            Some(Event::Start(Tag::Heading { level: deeper(level), id, classes, attrs }))
        }
        Event::End(TagEnd::Heading(level)) => Some(Event::End(TagEnd::Heading(deeper(level)))),
        // Narration is the teacher's: raw HTML in it is shown as text, never run.
        Event::Html(html) | Event::InlineHtml(html) => Some(Event::Text(html)),
        Event::Start(Tag::Link { ref dest_url, .. }) => {
            let keep = safe_link(dest_url);
            kept.push(keep);
            keep.then_some(event)
        }
        Event::Start(Tag::Image { ref dest_url, .. }) => {
            let keep = safe_image(dest_url);
            kept.push(keep);
            keep.then_some(event)
        }
        Event::End(TagEnd::Link | TagEnd::Image) => kept.pop().unwrap_or(true).then_some(event),
        other => Some(other),
    });
    let mut out = String::new();
    pulldown_cmark::html::push_html(&mut out, events);
    out
}

/// The first sentence of some markdown, as plain text.
fn first_sentence(text: &str) -> String {
    let mut plain = String::new();
    for event in Parser::new(text) {
        match event {
            Event::Text(t) | Event::Code(t) => plain.push_str(&t),
            Event::SoftBreak | Event::HardBreak => plain.push(' '),
            Event::End(TagEnd::Paragraph) if !plain.is_empty() => break,
            _ => {}
        }
    }
    let end = plain.find(". ").map_or(plain.len(), |i| i + 1);
    let sentence = plain[..end].trim();
    if sentence.chars().count() > 220 {
        let cut: String = sentence.chars().take(200).collect();
        format!("{}…", cut.trim_end())
    } else {
        sentence.to_owned()
    }
}

/// The index of the course, in teaching order.
pub(crate) fn index(lessons: &[CourseLesson], title: &str) -> String {
    let mut out = head(title, "");
    let _ = write!(
        out,
        "<body class=\"index\">\n<header>\n<h1>{}</h1>\n<p>{}, in teaching order. Each opens in the Rerun \
         viewer, here in the browser: nothing to install. Beside each viewer is the lesson's text, \
         step by step, with its questions to answer.</p>\n</header>\n<main>\n<ol class=\"course\">\n",
        escaped(title),
        count(lessons.len(), "lesson", "lessons")
    );
    for (index, lesson) in lessons.iter().enumerate() {
        let model = &lesson.lesson;
        let _ = write!(
            out,
            "<li>\n<a href=\"lessons/{stem}.html\"><span class=\"number\">{number}</span> \
             <span class=\"title\">{title}</span></a> <span class=\"steps\">{steps}</span>\n",
            stem = url_stem(&lesson.stem),
            number = number(lesson, index),
            title = escaped(&model.title),
            steps = count(model.last_step(), "step", "steps"),
        );
        let summary = first_sentence(&model.steps[0].narration);
        if !summary.is_empty() {
            let _ = writeln!(out, "<p class=\"summary\">{}</p>", escaped(&summary));
        }
        let questions: Vec<String> = model.questions().map(|(_, q)| format!("<li>{}</li>", escaped(&q.text))).collect();
        if !questions.is_empty() {
            let _ = writeln!(
                out,
                "<p class=\"asks\">It asks:</p>\n<ul class=\"questions\">\n{}\n</ul>",
                questions.join("\n")
            );
        }
        out.push_str("</li>\n");
    }
    out.push_str(
        "</ol>\n</main>\n<footer>Made with quatlesson. The viewer is the official Rerun web viewer \
         0.36.3; this site asks nothing of any other server.</footer>\n</body>\n</html>\n",
    );
    out
}

/// The previous and next lessons, as links.
fn neighbours(lessons: &[CourseLesson], index: usize) -> String {
    let link = |i: usize, rel: &str, arrow_before: bool| {
        let lesson = &lessons[i];
        let text = format!("{} {}", number(lesson, i), escaped(&lesson.lesson.title));
        let text = if arrow_before { format!("← {text}") } else { format!("{text} →") };
        format!("<a rel=\"{rel}\" href=\"{}.html\">{text}</a>", url_stem(&lesson.stem))
    };
    let mut parts = vec!["<a href=\"../index.html\">All lessons</a>".to_owned()];
    if index > 0 {
        parts.push(link(index - 1, "prev", true));
    }
    if index + 1 < lessons.len() {
        parts.push(link(index + 1, "next", false));
    }
    format!("<nav class=\"neighbours\">{}</nav>\n", parts.join(" · "))
}

/// The page of one lesson: the viewer on its recording, then its text.
pub(crate) fn lesson(lessons: &[CourseLesson], index: usize, options: &SiteOptions) -> String {
    let lesson = &lessons[index];
    let model = &lesson.lesson;
    let stem = url_stem(&lesson.stem);
    let name = escaped(&lesson.stem);
    let viewer = viewer_dir();
    let mut out = head(&model.title, "../");
    let mut watch = if options.watch { format!(" data-watch=\"/__watch/{stem}.json\"") } else { String::new() };
    if options.served {
        let _ = write!(watch, " data-answers=\"/__answer/{stem}/\"");
    }
    let _ = write!(
        out,
        "<body class=\"lesson\">\n<header>\n{nav}<h1><span class=\"number\">Lesson {number}</span> {title}</h1>\n\
         <p class=\"downloads\">{steps}. Download the <a href=\"{stem}.rrd\" download>recording</a> \
         (for the Rerun viewer, <code>rerun {name}.rrd</code>) or the \
         <a href=\"{stem}.lesson\" download>lesson script</a>.</p>\n</header>\n{bar}\
         <p id=\"watch-errors\" role=\"alert\" hidden></p>\n<div class=\"stage\">\n\
         <section class=\"viewer\" aria-label=\"The lesson in the Rerun viewer\">\n\
         <canvas id=\"viewer\" data-recording=\"{page}/{stem}.rrd\" data-wasm=\"../{viewer}/re_viewer_bg.wasm\"{watch}></canvas>\n\
         <p id=\"viewer-status\" role=\"status\">Starting the viewer…</p>\n\
         <noscript><p>The viewer needs JavaScript. The lesson's text is beside it.</p></noscript>\n\
         </section>\n<article id=\"text\" class=\"text\" aria-label=\"The lesson, step by step\">\n",
        nav = neighbours(lessons, index),
        number = number(lesson, index),
        title = escaped(&model.title),
        steps = count(model.last_step(), "step", "steps"),
        bar = step_bar(model),
        page = PAGE_RECORDINGS,
    );
    for (step, (start, end)) in lesson.spans().into_iter().enumerate() {
        let _ = write!(
            out,
            "<section class=\"step\" id=\"step-{step}\" data-start=\"{start}\" data-end=\"{end}\">\n{}{}</section>\n",
            markdown(&crate::output::narration::markdown(model, step)),
            questions(model, step),
        );
    }
    let _ = write!(
        out,
        "</article>\n</div>\n<footer>{}</footer>\n<script src=\"../{viewer}/re_viewer.js\"></script>\n\
         <script src=\"../site.js\"></script>\n</body>\n</html>\n",
        neighbours(lessons, index),
        viewer = viewer_dir(),
    );
    out
}

/// The bar of a lesson's steps: each step's number and title, previous and next, and the
/// controls of the viewer. Without the script, each step is a link to its text.
fn step_bar(lesson: &crate::model::Lesson) -> String {
    let mut out = String::from(
        "<nav class=\"stepbar\" aria-label=\"Steps\">\n\
         <button type=\"button\" id=\"step-prev\" aria-label=\"The step before\" title=\"The step before (←)\">←</button>\n<ol>\n",
    );
    for (index, step) in lesson.steps.iter().enumerate() {
        let title = if index == 0 { "Start" } else { step.title.as_str() };
        let _ = writeln!(
            out,
            "<li><a href=\"#step-{index}\" data-step=\"{index}\" title=\"Step {index}: {title}\">\
             <span class=\"n\">{index}</span> <span class=\"t\">{title}</span></a></li>",
            title = escaped(title)
        );
    }
    out.push_str(
        "</ol>\n<button type=\"button\" id=\"step-next\" aria-label=\"The next step\" title=\"The next step (→)\">→</button>\n\
         <span class=\"tools\"><button type=\"button\" id=\"full-viewer\" aria-pressed=\"false\" \
         title=\"Show the viewer's own panels: its timeline, blueprint and selection\">Full viewer</button> \
         <button type=\"button\" id=\"present\" aria-pressed=\"false\" title=\"Full screen, for a class (Esc leaves)\">Present</button></span>\n\
         </nav>\n",
    );
    out
}

/// The answer boxes of a step's questions, each checked in the page as `quatlesson quiz` checks
/// it: the answer's kind and components, its tolerance, its hint and how it is written.
fn questions(lesson: &crate::model::Lesson, step: usize) -> String {
    let mut out = String::new();
    for (index, question) in lesson.steps[step].questions.iter().enumerate() {
        let components: Vec<String> = question.answer.components().iter().map(|x| format!("{x}")).collect();
        let degrees = matches!(question.answer, crate::value::Value::Angle(_) | crate::value::Value::Angles(_));
        let _ = write!(
            out,
            "<form class=\"question\" id=\"question-{step}-{index}\" data-kind=\"{kind}\" data-answer=\"{answer}\" \
             data-tolerance=\"{tolerance}\" data-degrees=\"{degrees}\" data-short=\"{short}\" data-hint=\"{hint}\"{accept}>\n\
             <label>Your answer: <input name=\"answer\" autocomplete=\"off\" spellcheck=\"false\" \
             placeholder=\"a number, 90deg, (x, y, z) or (w, x, y, z)\"></label> <button type=\"submit\">Check</button>\n\
             <output class=\"verdict\" aria-live=\"polite\"></output>\n</form>\n",
            kind = question.answer.kind().article(),
            answer = components.join(" "),
            tolerance = question.tolerance,
            short = escaped(&question.answer.short()),
            hint = escaped(question.hint.as_deref().unwrap_or("")),
            accept = question.accept.as_ref().map_or_else(String::new, |condition| {
                format!(" data-accept=\"{}\"", escaped(&condition_json(condition).to_string()))
            }),
        );
    }
    out
}

/// An `accept` condition as `site.js` reads it: `{text, clauses: [{text, compare, left: {text,
/// literal, term}, right, tolerance}]}`, each term `["value", kind, components]`, `["answer"]`, `["neg", t]`, `[op, t, t]`, `["call", name,
/// [t…]]` or `["component", t, name]`.
fn condition_json(condition: &crate::model::condition::Condition) -> serde_json::Value {
    use crate::model::condition::{Side, Term};
    use crate::value::Operator;
    use serde_json::json;
    // As deep as the expression it was folded from, which the parser bounds.
    fn term(t: &Term) -> serde_json::Value {
        match t {
            Term::Value(value) => json!(["value", value.kind().article(), value.components()]),
            Term::Answer => json!(["answer"]),
            Term::Negate(inner) => json!(["neg", term(inner)]),
            Term::Binary(op, left, right) => {
                let op = match op {
                    Operator::Add => "+",
                    Operator::Sub => "-",
                    Operator::Mul => "*",
                    Operator::Div => "/",
                    Operator::Pow => unreachable!("a condition has no power of the answer"),
                };
                json!([op, term(left), term(right)])
            }
            Term::Call(function, args) => json!(["call", function.name(), args.iter().map(term).collect::<Vec<_>>()]),
            Term::Component(inner, component) => json!(["component", term(inner), component.name()]),
        }
    }
    let side = |side: &Side| json!({ "text": side.text, "literal": side.literal, "term": term(&side.term) });
    let clauses: Vec<serde_json::Value> = condition
        .clauses
        .iter()
        .map(|clause| {
            json!({
                "text": clause.text,
                "compare": clause.compare.sign(),
                "left": side(&clause.left),
                "right": side(&clause.right),
                "tolerance": clause.tolerance,
            })
        })
        .collect();
    json!({ "text": condition.text, "clauses": clauses })
}

/// The page of a lesson whose file was deleted while the course was served.
pub(crate) fn removed(title: &str) -> String {
    let mut out = head(title, "../");
    let _ = write!(
        out,
        "<body class=\"lesson\">\n<header>\n<h1>{title}</h1>\n<p role=\"alert\">This lesson was removed: its file \
         was deleted. See <a href=\"../index.html\">all lessons</a>.</p>\n</header>\n</body>\n</html>\n",
        title = escaped(title)
    );
    out
}

/// The one page of a live session: the viewer, following the presenter through the server the
/// page came from.
pub(crate) fn live(lesson: &crate::model::Lesson) -> String {
    let viewer = viewer_dir();
    let mut out = head(&lesson.title, "");
    let _ = write!(
        out,
        "<body class=\"lesson live\">\n<header>\n<h1><span class=\"number\">Live</span> {title}</h1>\n\
         <p>The viewer follows the presenter: each step appears here as it is shown, with its questions.</p>\n</header>\n\
         <div class=\"stage\">\n<section class=\"viewer\" aria-label=\"The lesson in the Rerun viewer\">\n\
         <canvas id=\"viewer\" data-live=\"proxy\" data-steps=\"/__live/step.json\" data-answers=\"/__answer/live/\" \
         data-wasm=\"{viewer}/re_viewer_bg.wasm\"></canvas>\n\
         <p id=\"viewer-status\" role=\"status\">Starting the viewer…</p>\n\
         <noscript><p>The viewer needs JavaScript.</p></noscript>\n</section>\n\
         <article id=\"text\" class=\"text\" aria-label=\"The step being presented\" aria-live=\"polite\">\n",
        title = escaped(&lesson.title),
    );
    for step in 0..lesson.steps.len() {
        let _ = write!(
            out,
            "<section class=\"step\" id=\"step-{step}\">\n{}{}</section>\n",
            markdown(&crate::output::narration::markdown(lesson, step)),
            questions(lesson, step),
        );
    }
    let _ = write!(
        out,
        "</article>\n</div>\n<script src=\"{viewer}/re_viewer.js\"></script>\n<script src=\"site.js\"></script>\n</body>\n</html>\n"
    );
    out
}

/// How the pages look: readable text, and a dark viewer, whose theme the labels read on.
pub(crate) const STYLE: &str = include_str!("site.css");

/// The pages' one script: it starts the official web viewer on the lesson's recording and
/// teaches with it: the step bar, `#step-K` in the address, each step's motion played on the
/// `time` timeline when it is entered, the text following the viewer's own time cursor, the
/// viewer's panels folded away, a presenter mode, and the questions checked in the page as
/// `quatlesson quiz` checks them. When the server watches the lesson, it loads each new
/// recording as it is made. It asks nothing of any origin but its own.
pub(crate) const SCRIPT: &str = include_str!("site.js");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn narration_links_only_to_the_web_mail_and_relative_paths() {
        for (text, kept) in [
            ("[a](https://example.org/q)", true),
            ("[a](http://example.org/q)", true),
            ("[a](mailto:teacher@example.org)", true),
            ("[a](06-worked-example.html#step-3)", true),
            ("[a](../index.html)", true),
            ("[a](javascript:alert(1))", false),
            ("[a](JaVaScRiPt:alert(1))", false),
            ("[a]( javascript:alert(1))", false),
            ("[a](<java\tscript:alert(1)>)", false),
            ("[a](vbscript:msgbox)", false),
            ("[a](data:text/html,<script>alert(1)</script>)", false),
            ("<javascript:alert(1)>", false),
            ("[a][r]\n\n[r]: javascript:alert(1)", false),
            ("[a](file:///etc/passwd)", false),
        ] {
            let html = markdown(text);
            assert_eq!(html.contains("<a "), kept, "{text} gave {html}");
            assert!(!html.to_ascii_lowercase().contains("href=\"javascript"), "{html}");
        }
    }

    #[test]
    fn narration_shows_only_the_sites_own_images_and_others_as_their_text() {
        for (text, kept) in [
            ("![the axes](axes.png)", true),
            ("![the axes](../img/axes.png)", true),
            ("![the axes](https://tracker.example/pixel.png)", false),
            ("![the axes](//tracker.example/pixel.png)", false),
            ("![the axes](/\\tracker.example/pixel.png)", false),
            ("![the axes](data:image/svg+xml,<svg onload=alert(1)>)", false),
            ("![the axes](javascript:alert(1))", false),
        ] {
            let html = markdown(text);
            assert_eq!(html.contains("<img"), kept, "{text} gave {html}");
            assert!(html.contains("the axes"), "the text is kept: {html}");
        }
    }

    #[test]
    fn a_stem_in_a_url_is_percent_encoded() {
        assert_eq!(url_stem("06-worked-example"), "06-worked-example");
        assert_eq!(url_stem("a?b#c"), "a%3Fb%23c");
        assert_eq!(url_stem("%2e%2e"), "%252e%252e");
        assert_eq!(url_stem("javascript:alert(1)"), "javascript%3Aalert%281%29");
        assert_eq!(url_stem("x\"y"), "x%22y");
    }
}
