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
             data-tolerance=\"{tolerance}\" data-degrees=\"{degrees}\" data-short=\"{short}\" data-hint=\"{hint}\">\n\
             <label>Your answer: <input name=\"answer\" autocomplete=\"off\" spellcheck=\"false\" \
             placeholder=\"a number, 90deg, (x, y, z) or (w, x, y, z)\"></label> <button type=\"submit\">Check</button>\n\
             <output class=\"verdict\" aria-live=\"polite\"></output>\n</form>\n",
            kind = question.answer.kind().article(),
            answer = components.join(" "),
            tolerance = question.tolerance,
            short = escaped(&question.answer.short()),
            hint = escaped(question.hint.as_deref().unwrap_or("")),
        );
    }
    out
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
pub(crate) const STYLE: &str = r#"/* quatlesson: the course's pages. */
:root { color-scheme: light; --ink: #1b1f24; --soft: #59636e; --line: #d0d7de; --accent: #0b63c5; --now: #fff6d6; }
* { box-sizing: border-box; }
body { margin: 0; font: 17px/1.55 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: var(--ink); background: #fbfbfc; }
header, main, footer, .neighbours, #watch-errors { max-width: 60rem; margin: 0 auto; padding: 0 1.25rem; }
body.lesson header, body.lesson footer { max-width: none; padding: 0 1.25rem; }
header { padding-top: 1rem; }
h1 { font-size: 1.6rem; line-height: 1.25; margin: 0.5rem 0; }
h1 .number { display: block; font-size: 0.95rem; color: var(--soft); font-weight: 600; }
a { color: var(--accent); }
code { font: 0.92em ui-monospace, "SFMono-Regular", Menlo, Consolas, monospace; background: #eef1f4; padding: 0.05em 0.3em; border-radius: 4px; }
button { font: inherit; font-size: 0.95rem; border: 1px solid var(--line); background: white; color: var(--ink); border-radius: 6px; padding: 0.25rem 0.7rem; cursor: pointer; }
button:hover:not(:disabled) { border-color: var(--accent); }
button:disabled { color: #a0a7ae; cursor: default; }
button[aria-pressed="true"] { background: var(--accent); color: white; border-color: var(--accent); }
.course { list-style: none; padding: 0; }
.course > li { border-top: 1px solid var(--line); padding: 0.9rem 0; }
.course .number { color: var(--soft); font-variant-numeric: tabular-nums; margin-right: 0.4rem; }
.course .title { font-weight: 600; font-size: 1.1rem; }
.course .steps { color: var(--soft); margin-left: 0.5rem; white-space: nowrap; }
.course .summary { margin: 0.3rem 0; }
.course .asks { margin: 0.3rem 0 0; color: var(--soft); }
.course .questions { margin: 0.1rem 0; }
.stepbar { display: flex; align-items: center; gap: 0.5rem; padding: 0.4rem 1.25rem; border-top: 1px solid var(--line); border-bottom: 1px solid var(--line); background: white; position: sticky; top: 0; z-index: 2; }
.stepbar ol { display: flex; gap: 0.3rem; list-style: none; margin: 0; padding: 0.1rem 0; overflow-x: auto; flex: 1; scrollbar-width: thin; }
.stepbar li a { display: flex; gap: 0.35rem; align-items: baseline; white-space: nowrap; text-decoration: none; color: var(--ink); border: 1px solid var(--line); border-radius: 6px; padding: 0.15rem 0.55rem; font-size: 0.92rem; }
.stepbar li a .n { font-weight: 700; font-variant-numeric: tabular-nums; color: var(--soft); }
.stepbar li a .t { max-width: 9rem; overflow: hidden; text-overflow: ellipsis; }
.stepbar li a[aria-current] { background: var(--accent); border-color: var(--accent); color: white; }
.stepbar li a[aria-current] .n { color: white; }
.stepbar li a[aria-current] .t { max-width: 22rem; }
.stepbar .tools { display: flex; gap: 0.3rem; white-space: nowrap; }
body.lesson { height: 100vh; display: flex; flex-direction: column; }
body.lesson > header, body.lesson > footer, .stepbar, #watch-errors { flex: none; }
body.lesson > header, body.lesson > footer { margin: 0; width: 100%; }
.stage { display: grid; grid-template-columns: minmax(0, 3fr) minmax(20rem, 2fr); flex: 1 1 auto; min-height: 24rem; }
.viewer { position: relative; min-height: 26rem; background: #0d1011; }
.viewer canvas { position: absolute; inset: 0; width: 100%; height: 100%; }
#viewer-status { position: absolute; top: 45%; width: 100%; text-align: center; color: #cad8de; margin: 0; }
#watch-errors { white-space: pre-wrap; font: 0.9rem ui-monospace, monospace; background: #fff1f0; border: 1px solid #f0b5b0; padding: 0.75rem; max-width: none; margin: 0.5rem 1.25rem; max-height: 35vh; overflow: auto; }
.text { overflow-y: auto; padding: 0 1.25rem 2rem; border-left: 1px solid var(--line); background: #fbfbfc; }
.text .step { border-top: 1px solid var(--line); padding: 0.25rem 0.75rem 0.5rem; margin: 0 -0.75rem; }
.text .step.current { background: var(--now); border-left: 4px solid #d9a400; }
.text blockquote { border-left: 4px solid var(--accent); margin: 0.75rem 0; padding: 0.1rem 0.9rem; background: #f1f6fd; }
.text table { border-collapse: collapse; margin: 0.75rem 0; }
.text th, .text td { border: 1px solid var(--line); padding: 0.25rem 0.6rem; text-align: left; }
.question { margin: 0.5rem 0 0.9rem; padding: 0.6rem 0.75rem; border: 1px solid var(--line); border-radius: 8px; background: white; }
.question input { font: 1rem ui-monospace, monospace; width: min(100%, 17rem); padding: 0.25rem 0.4rem; border: 1px solid var(--line); border-radius: 5px; }
.question .verdict { display: block; margin-top: 0.4rem; }
.question.right { border-color: #2f9e44; background: #effaf1; }
.question.wrong { border-color: #d9480f; background: #fff4ee; }
footer { color: var(--soft); font-size: 0.9rem; padding-top: 1rem; padding-bottom: 2rem; }
body.presenting header, body.presenting footer, body.presenting .neighbours { display: none; }
body.presenting .stage { grid-template-columns: minmax(0, 7fr) minmax(22rem, 3fr); }
body.presenting .text { font-size: 1.25rem; }
body.live .text .step:not(.current) { display: none; }
@media (max-width: 60rem) {
  body.lesson { height: auto; display: block; }
  .stage, body.presenting .stage { display: block; height: auto; }
  .viewer { height: 62vh; }
  .text { border-left: none; overflow: visible; }
  .stepbar .t { display: none; }
  .stepbar li a[aria-current] .t { display: inline; }
  body.stepping .text .step:not(.current) { display: none; }
}
@media print { body.lesson { height: auto; display: block; } .viewer, .neighbours, .stepbar, #watch-errors, .question { display: none; } .stage { display: block; height: auto; } .text { overflow: visible; } body { background: white; } }
"#;

/// The pages' one script: it starts the official web viewer on the lesson's recording and
/// teaches with it: the step bar, `#step-K` in the address, each step's motion played on the
/// `time` timeline when it is entered, the text following the viewer's own time cursor, the
/// viewer's panels folded away, a presenter mode, and the questions checked in the page as
/// `quatlesson quiz` checks them. When the server watches the lesson, it loads each new
/// recording as it is made. It asks nothing of any origin but its own.
pub(crate) const SCRIPT: &str = r##"// quatlesson: a lesson in the official Rerun web viewer, step by step.
"use strict";
(function () {
  const canvas = document.getElementById("viewer");
  let text = document.getElementById("text");
  let steps = readSteps();
  function readSteps() {
    return Array.from(document.querySelectorAll("#text > .step")).map(function (section, index) {
      return { index: index, section: section, start: Number(section.dataset.start), end: Number(section.dataset.end) };
    });
  }
  function links() { return Array.from(document.querySelectorAll(".stepbar a[data-step]")); }
  const NS = 1e9; // the `time` timeline counts nanoseconds
  // A time in seconds on the timeline, rounded as the recording rounds it: truncated, a step
  // that starts at 149.0909… s would be shown a nanosecond early, with the step before's text.
  function ns(seconds) { return Math.round(seconds * NS); }

  // ---- Answers, checked as `quatlesson quiz` checks them. ----

  // The answer forms `quiz` names: numbers, angles (90deg, 90°, pi/2 rad), vectors (x, y, z),
  // quaternions (w, x, y, z) and complex numbers (a, b), with + − · / ^, sqrt, sin, cos, tan,
  // pi and tau. Anything else is not read.
  function readAnswer(source) {
    const tokens = [];
    const re = /\s*(?:(\d+(?:\.\d*)?(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)|([A-Za-z_]\w*|°)|(\S))/gy;
    let m;
    re.lastIndex = 0;
    while (re.lastIndex < source.length && (m = re.exec(source)) !== null) {
      if (m[0].trim() === "") break;
      const at = m.index + m[0].length - m[0].trimStart().length;
      if (m[1] !== undefined) tokens.push({ kind: "number", value: Number(m[1]), start: at, end: re.lastIndex });
      else if (m[2] !== undefined) tokens.push({ kind: "word", value: m[2], start: at, end: re.lastIndex });
      else tokens.push({ kind: "symbol", value: m[3], start: at, end: re.lastIndex });
    }
    let position = 0;
    const UNITS = { deg: Math.PI / 180, "°": Math.PI / 180, degrees: Math.PI / 180, rad: 1, radians: 1 };
    function fail(message) { throw new Error(message); }
    function peek() { return tokens[position]; }
    function eat(symbol) {
      const token = peek();
      if (token && token.kind === "symbol" && token.value === symbol) { position += 1; return true; }
      return false;
    }
    function unitOf(value) {
      const token = peek();
      if (!token || token.kind !== "word" || !(token.value in UNITS)) return value;
      position += 1;
      if (value.kind === "an angle") fail("a unit twice");
      if (value.kind !== "a number") fail("a unit on something that is not a number");
      return { kind: "an angle", c: [value.c[0] * UNITS[token.value]] };
    }
    function withUnit() { return unitOf(sum()); }
    function sum() {
      let value = product();
      for (;;) {
        if (eat("+")) value = arith("+", value, product());
        else if (eat("-") || eat("−")) value = arith("-", value, product());
        else return value;
      }
    }
    function product() {
      let value = unary();
      for (;;) {
        if (eat("*") || eat("·")) value = arith("*", value, unary());
        else if (eat("/")) value = arith("/", value, unary());
        else return value;
      }
    }
    function unary() {
      if (eat("-") || eat("−")) return arith("*", { kind: "a number", c: [-1] }, unary());
      if (eat("+")) return unary();
      return power();
    }
    function power() {
      const base = atom();
      if (eat("^")) return arith("^", base, unary());
      return base;
    }
    function atom() {
      const token = peek();
      if (!token) fail("an answer that ends too soon");
      if (token.kind === "number") {
        position += 1;
        const value = { kind: "a number", c: [token.value] };
        const next = peek();
        if (next && next.kind === "word" && next.start === token.end && next.value in UNITS) return unitOf(value);
        if (next && next.kind === "word" && next.start === token.end) fail("a number run into a word");
        return value;
      }
      if (eat("(")) {
        const items = [withUnit()];
        while (eat(",")) items.push(withUnit());
        if (!eat(")")) fail("a bracket not closed");
        return tuple(items);
      }
      if (token.kind === "word") {
        position += 1;
        if (token.value === "pi") return { kind: "a number", c: [Math.PI] };
        if (token.value === "tau") return { kind: "a number", c: [2 * Math.PI] };
        const functions = { sqrt: Math.sqrt, sin: Math.sin, cos: Math.cos, tan: Math.tan };
        if (token.value in functions && eat("(")) {
          const argument = withUnit();
          if (!eat(")")) fail("a bracket not closed");
          if (argument.kind !== "a number" && !(argument.kind === "an angle" && token.value !== "sqrt")) {
            fail(token.value + " of " + argument.kind);
          }
          return { kind: "a number", c: [functions[token.value](argument.c[0])] };
        }
        fail("a name this page does not know: " + token.value);
      }
      fail("an answer it cannot read at “" + token.value + "”");
    }
    function tuple(items) {
      if (items.length === 1) return items[0];
      const numbers = items.every(function (v) { return v.kind === "a number"; });
      const angles = items.every(function (v) { return v.kind === "an angle"; });
      const c = items.map(function (v) { return v.c[0]; });
      if (numbers && items.length === 2) return { kind: "a quaternion", c: [c[0], c[1], 0, 0] };
      if (numbers && items.length === 3) return { kind: "a vector", c: c };
      if (numbers && items.length === 4) return { kind: "a quaternion", c: c };
      if (angles && items.length === 3) return { kind: "three angles", c: c };
      fail("a list of values this page does not read");
    }
    function arith(op, a, b) {
      const n = function (x) { return { kind: "a number", c: [x] }; };
      const same = a.kind === b.kind;
      const scalar = function (v) { return v.kind === "a number"; };
      if (scalar(a) && scalar(b)) {
        const x = a.c[0], y = b.c[0];
        return n(op === "+" ? x + y : op === "-" ? x - y : op === "*" ? x * y : op === "/" ? x / y : Math.pow(x, y));
      }
      if (op === "^") fail("a power of " + a.kind);
      if ((op === "+" || op === "-") && same && a.kind !== "a number") {
        return { kind: a.kind, c: a.c.map(function (x, i) { return op === "+" ? x + b.c[i] : x - b.c[i]; }) };
      }
      if (op === "*" && scalar(a) && b.kind !== "a quaternion") return { kind: b.kind, c: b.c.map(function (x) { return a.c[0] * x; }) };
      if (op === "*" && scalar(b) && a.kind !== "a quaternion") return { kind: a.kind, c: a.c.map(function (x) { return x * b.c[0]; }) };
      if (op === "/" && scalar(b) && a.kind !== "a quaternion") return { kind: a.kind, c: a.c.map(function (x) { return x / b.c[0]; }) };
      if (op === "/" && a.kind === "an angle" && b.kind === "an angle") return n(a.c[0] / b.c[0]);
      fail("this page cannot work out " + a.kind + " " + op + " " + b.kind);
    }
    if (tokens.length === 0) fail("no answer");
    const value = withUnit();
    if (position < tokens.length) fail("more after the answer, at “" + tokens[position].value + "”");
    return value;
  }

  // `quatlesson quiz`'s verdict on `given` (its text) for the question of `form`.
  function judge(question, given) {
    let value;
    try {
      value = readAnswer(given);
    } catch (error) {
      return { verdict: "unreadable", reason: error.message };
    }
    const answer = { kind: question.kind, c: question.answer };
    if (answer.kind === "an angle" && value.kind === "a number") value = { kind: "an angle", c: [value.c[0] * Math.PI / 180] };
    if (answer.kind === "three angles" && value.kind === "a vector") {
      value = { kind: "three angles", c: value.c.map(function (x) { return x * Math.PI / 180; }) };
    }
    if (answer.kind === "a quaternion" && value.kind === "a number") value = { kind: "a quaternion", c: [value.c[0], 0, 0, 0] };
    if (answer.kind !== value.kind) return { verdict: "wrong kind", given: value.kind, expected: answer.kind };
    const difference = function (sign) {
      let worst = 0;
      for (let i = 0; i < answer.c.length; i += 1) {
        const d = Math.abs(answer.c[i] - sign * value.c[i]);
        if (Number.isNaN(d) || Number.isNaN(worst)) return NaN;
        worst = Math.max(worst, d);
      }
      return worst;
    };
    if (difference(1) <= question.tolerance) return { verdict: "right" };
    if (answer.kind === "a quaternion" && difference(-1) <= question.tolerance) return { verdict: "other sign" };
    let worst = 0;
    answer.c.forEach(function (x, i) { if (Math.abs(x - value.c[i]) > Math.abs(answer.c[worst] - value.c[worst])) worst = i; });
    const length = answer.kind === "a quaternion" ? Math.hypot.apply(null, value.c) : null;
    return { verdict: "wrong", by: difference(1), component: worst, length: length };
  }

  // A number as `quatlesson` writes a magnitude: six decimals at most, or 1.4e-7.
  function magnitude(x) {
    if (x === 0 || (Math.abs(x) >= 1e-3 && Math.abs(x) < 1e6)) {
      return x.toFixed(6).replace(/0+$/, "").replace(/\.$/, "").replace(/^-(0(\.0*)?)$/, "$1");
    }
    return x.toExponential(1).replace(".0e", "e").replace("e+", "e");
  }

  function questionOf(form) {
    return {
      kind: form.dataset.kind,
      answer: form.dataset.answer.split(" ").map(Number),
      tolerance: Number(form.dataset.tolerance),
      degrees: form.dataset.degrees === "true",
      short: form.dataset.short,
      hint: form.dataset.hint,
    };
  }

  function inUnits(question, x) {
    return question.degrees ? magnitude(x * 180 / Math.PI) + "°" : magnitude(x);
  }

  // What the page says to an answer: the words of `quiz`.
  function say(question, result, tries) {
    const last = tries >= 3;
    const hint = last ? "The answer is " + question.short + "." : question.hint ? "Hint: " + question.hint + " Try again." : "Try again.";
    switch (result.verdict) {
      case "right": return { right: true, text: "Right." };
      case "other sign": return { right: true, text: "Right. You gave −q: it is the same rotation, because the sandwich (−q) v (−q)⁻¹ equals q v q⁻¹, so q and −q turn every vector alike. The lesson's answer is " + question.short + "." };
      case "wrong": {
        const names = { "a vector": ["x", "y", "z"], "a quaternion": ["w", "x", "y", "z"] };
        const what = names[question.kind] ? "its " + names[question.kind][result.component] + " component"
          : question.kind === "three angles" ? "its " + ["first", "second", "third"][result.component] + " angle" : "it";
        let text = "Not quite: " + what + " is off by " + inUnits(question, result.by) + "; an answer within "
          + inUnits(question, question.tolerance) + " of the lesson's counts as right.";
        if (result.length !== null && Math.abs(result.length - 1) > Math.max(question.tolerance, 1e-3)) {
          text += " A rotation's quaternion has length 1; this one has length " + magnitude(result.length) + ".";
        }
        return { right: false, text: text + " " + hint };
      }
      case "wrong kind": return { right: false, text: "That is " + result.given + ", but the answer is " + result.expected + ". " + hint };
      default: return { right: false, text: "That is not a value I can read (" + result.reason + "); try again." };
    }
  }

  // Answers are checked wherever their form is: the text may be replaced by a new version.
  document.addEventListener("submit", function (event) {
    const form = event.target.closest ? event.target.closest("form.question") : null;
    if (!form) return;
    event.preventDefault();
    const input = form.elements.answer;
    const given = input.value.trim();
    if (given === "") return;
    const question = questionOf(form);
    const result = judge(question, given);
    const tries = Number(form.dataset.tries || 0) + (result.verdict === "unreadable" ? 0 : 1);
    form.dataset.tries = String(tries);
    const said = say(question, result, tries);
    const verdict = form.querySelector(".verdict");
    verdict.textContent = said.text;
    verdict.scrollIntoView({ block: "nearest" });
    form.classList.toggle("right", said.right);
    form.classList.toggle("wrong", !said.right);
    form.dataset.verdict = result.verdict;
    draw(form, given, result);
  });

  let answersOpen = false;
  // With a quatlesson server, a vector or quaternion answer is drawn in the scene beside the
  // lesson's own, labelled "your answer": the server records it into the lesson's recording.
  function draw(form, given, result) {
    if (!canvas || !canvas.dataset.answers || !handle || result.verdict === "unreadable") return;
    const kind = form.dataset.kind;
    if (kind !== "a vector" && kind !== "a quaternion") return;
    const url = new URL(canvas.dataset.answers + form.id + ".rrd?answer=" + encodeURIComponent(given), window.location.href);
    fetch(url, { cache: "no-store" })
      .then(function (response) { return response.status === 200 ? response.arrayBuffer() : null; })
      .then(function (bytes) {
        if (!bytes) return;
        if (!answersOpen) {
          handle.open_channel("answers", "your answers");
          answersOpen = true;
        }
        handle.send_rrd_to_channel("answers", new Uint8Array(bytes));
      })
      .catch(function () {});
    // Through a channel of the page's into the open recording: a receiver of its own would
    // close the lesson (the viewer 0.36.3 takes a second source of one recording for a new one).
  }

  // ---- Steps. ----

  let current = -1;
  let handle = null;
  let recordingId = null;
  let playing = null; // the step whose motion plays, while it does
  let pending = null; // what to show once the viewer has the recording

  function stepFromHash() {
    const match = /^#step-(\d+)$/.exec(window.location.hash);
    return match ? Math.min(Number(match[1]), steps.length - 1) : null;
  }

  // Shows step `k` in the bar and the text; `how` is "play" (its motion from its start),
  // "jump" (its end state at once) or "follow" (the viewer is already there).
  function show(k, how, push) {
    if (steps.length === 0) return;
    k = Math.max(0, Math.min(steps.length - 1, k));
    if (push && k !== current) window.history.pushState({ step: k }, "", "#step-" + k);
    current = k;
    links().forEach(function (link, i) {
      if (i !== k) {
        link.removeAttribute("aria-current");
        return;
      }
      link.setAttribute("aria-current", "step");
      // The current step in sight in the bar, which scrolls sideways when the steps are many.
      const bar = link.closest("ol");
      const left = link.offsetLeft - bar.offsetLeft;
      if (left < bar.scrollLeft || left + link.offsetWidth > bar.scrollLeft + bar.clientWidth) {
        bar.scrollLeft = Math.max(0, left - bar.clientWidth / 3);
      }
    });
    steps.forEach(function (step, i) { step.section.classList.toggle("current", i === k); });
    if (how !== "follow") reveal("smooth");
    const prev = document.getElementById("step-prev");
    const next = document.getElementById("step-next");
    if (prev) prev.disabled = k === 0;
    if (next) next.disabled = k === steps.length - 1;
    if (how !== "follow") drive(k, how);
  }

  // The current step's text in sight, at the top of the text beside the viewer.
  function reveal(behavior) {
    if (!text || current < 0) return;
    text.scrollTo({ top: steps[current].section.offsetTop - text.offsetTop, behavior: behavior });
  }
  window.addEventListener("resize", function () { reveal("auto"); });

  // Moves the viewer's time to step `k`: plays its motion, or shows its end at once.
  function drive(k, how) {
    if (!ready()) {
      pending = { k: k, how: how };
      return;
    }
    const step = steps[k];
    handle.set_active_timeline(recordingId, "time");
    if (how === "play" && step.end > step.start) {
      handle.set_time_for_timeline(recordingId, "time", ns(step.start));
      handle.set_playing(recordingId, true);
      playing = k;
      window.requestAnimationFrame(watchPlay);
    } else {
      playing = null;
      handle.set_playing(recordingId, false);
      handle.set_time_for_timeline(recordingId, "time", ns(step.end));
    }
  }

  // Stops the motion at its step's end.
  function watchPlay() {
    if (playing === null || !ready()) return;
    const step = steps[playing];
    const time = handle.get_time_for_timeline(recordingId, "time");
    if (time === undefined || time === null || time >= ns(step.end) || !handle.get_playing(recordingId)) {
      handle.set_playing(recordingId, false);
      handle.set_time_for_timeline(recordingId, "time", ns(step.end));
      playing = null;
      return;
    }
    window.requestAnimationFrame(watchPlay);
  }

  function ready() {
    if (!handle) return false;
    if (!recordingId) recordingId = handle.get_active_recording_id() || null;
    if (!recordingId) return false;
    const range = handle.get_timeline_time_range(recordingId, "time");
    return Boolean(range);
  }

  // The step the viewer's own cursor is in, when a student drags it.
  function stepAtCursor() {
    const timeline = handle.get_active_timeline(recordingId);
    const time = handle.get_time_for_timeline(recordingId, timeline || "time");
    if (time === undefined || time === null) return null;
    if (timeline === "step") return Math.round(time);
    if (timeline !== "time") return null;
    let k = 0;
    while (k + 1 < steps.length && ns(steps[k + 1].start) <= time + 1) k += 1;
    return k;
  }

  function follow() {
    if (ready()) {
      if (pending) {
        const asked = pending;
        pending = null;
        drive(asked.k, asked.how);
      } else if (playing === null) {
        const k = stepAtCursor();
        if (k !== null && k !== current && k < steps.length) {
          show(k, "follow", false);
          window.history.replaceState({ step: k }, "", "#step-" + k);
        }
      }
    }
    window.setTimeout(follow, 200);
  }

  function go(k) {
    if (k === current) return show(k, "play", false);
    show(k, k > current ? "play" : "jump", true);
  }

  // A live page follows the presenter, whose step the server says; it never moves the viewer.
  const live = Boolean(canvas && canvas.dataset.live);
  if (live && canvas.dataset.steps) {
    const followPresenter = function () {
      fetch(canvas.dataset.steps, { cache: "no-store" })
        .then(function (response) { return response.json(); })
        .then(function (state) { if (state.step !== current && state.step < steps.length) show(state.step, "follow", false); })
        .catch(function () {})
        .finally(function () { window.setTimeout(followPresenter, 500); });
    };
    followPresenter();
  }
  if (steps.length > 0 && !live) {
    document.addEventListener("click", function (event) {
      const link = event.target.closest ? event.target.closest(".stepbar a[data-step]") : null;
      if (!link) return;
      event.preventDefault();
      go(Number(link.dataset.step));
    });
    const prev = document.getElementById("step-prev");
    const next = document.getElementById("step-next");
    if (prev) prev.addEventListener("click", function () { go(current - 1); });
    if (next) next.addEventListener("click", function () { go(current + 1); });
    window.addEventListener("popstate", function () {
      const k = stepFromHash();
      show(k === null ? 0 : k, k === current + 1 ? "play" : "jump", false);
    });
    let typed = "";
    let typedAt = 0;
    // On the window, before the viewer's canvas takes them: the arrows and numbers are the
    // lesson's, wherever the focus is but in a box being typed in.
    window.addEventListener("keydown", function (event) {
      const target = event.target;
      if (target && (target.tagName === "INPUT" || target.tagName === "TEXTAREA" || target.isContentEditable)) return;
      if (event.ctrlKey || event.metaKey || event.altKey) return;
      let k = null;
      if (event.key === "ArrowRight") k = current + 1;
      else if (event.key === "ArrowLeft") k = current - 1;
      else if (/^[0-9]$/.test(event.key)) {
        const now = Date.now();
        typed = now - typedAt < 800 ? typed + event.key : event.key;
        typedAt = now;
        if (Number(typed) < steps.length) k = Number(typed);
      } else if (event.key === "Escape" && document.body.classList.contains("presenting")) {
        document.getElementById("present").click();
      }
      if (k === null) return;
      event.preventDefault();
      event.stopPropagation();
      go(k);
    }, true);
    const first = stepFromHash();
    document.body.classList.add("stepping");
    // `#step-K` names the step, not a place to scroll the page to: the text scrolls instead. The
    // address loses it until the page has loaded, so that the browser does not scroll to it.
    if ("scrollRestoration" in window.history) window.history.scrollRestoration = "manual";
    if (first !== null) {
      const address = window.location.pathname + window.location.search;
      window.history.replaceState({ step: first }, "", address);
      window.addEventListener("load", function () {
        window.history.replaceState({ step: first }, "", address + "#step-" + current);
        window.scrollTo(0, 0);
      });
    }
    show(first === null ? 0 : first, first === null ? "jump" : "play", false);
  }

  // ---- The viewer. ----

  const present = document.getElementById("present");
  if (present) {
    present.addEventListener("click", function () {
      const on = !document.body.classList.contains("presenting");
      document.body.classList.toggle("presenting", on);
      present.setAttribute("aria-pressed", String(on));
      window.requestAnimationFrame(function () { reveal("auto"); });
      if (on && document.documentElement.requestFullscreen) document.documentElement.requestFullscreen().catch(function () {});
      if (!on && document.fullscreenElement) document.exitFullscreen().catch(function () {});
    });
    document.addEventListener("fullscreenchange", function () {
      if (!document.fullscreenElement && document.body.classList.contains("presenting")) {
        document.body.classList.remove("presenting");
        present.setAttribute("aria-pressed", "false");
      }
    });
  }

  if (!canvas) {
    window.quatlesson = { judge: function (form, given) { return judge(questionOf(form), given); } };
    return;
  }
  const status = document.getElementById("viewer-status");
  // The viewer needs the recording's absolute address; the page's own gives it. A live page
  // follows the session's stream through the server it came from, which only reads it.
  let recording = canvas.dataset.live
    ? "rerun+http://" + window.location.host + "/proxy"
    : new URL(canvas.dataset.recording, window.location.href).href;
  const wasm = new URL(canvas.dataset.wasm, window.location.href);
  const query = new URLSearchParams(window.location.search);

  wasm_bindgen({ module_or_path: wasm })
    .then(function () {
      const viewer = new wasm_bindgen.WebHandle({
        url: [recording],
        hide_welcome_screen: true,
        enable_history: false,
        // The light theme, as the page is: the web viewer 0.36.3 takes the system's theme on a
        // browser's first visit whatever it is asked, so the labels' colours read on both.
        theme: query.get("theme") || "light",
        render_backend: query.get("renderer") || undefined,
      });
      return viewer.start(canvas).then(function () {
        handle = viewer;
        window.quatlesson = {
          handle: viewer,
          recording: function () { return recording; },
          step: function () { return current; },
          spans: steps.map(function (s) { return [s.start, s.end]; }),
          judge: function (form, given) { return judge(questionOf(form), given); },
        };
        status.hidden = true;
        // A student's view: the 3D view, the narration and the plots, without the viewer's own
        // panels; "Full viewer" shows them.
        if (steps.length > 0 && !live) {
          viewer.override_panel_state("top", "hidden");
          viewer.override_panel_state("blueprint", "hidden");
          viewer.override_panel_state("selection", "hidden");
          viewer.override_panel_state("time", "collapsed");
          viewer.toggle_panel_overrides(true);
          const full = document.getElementById("full-viewer");
          if (full) {
            full.addEventListener("click", function () {
              const on = full.getAttribute("aria-pressed") !== "true";
              viewer.toggle_panel_overrides(!on);
              full.setAttribute("aria-pressed", String(on));
            });
          }
          follow();
        }
        if (canvas.dataset.watch) {
          watch(viewer, canvas.dataset.watch);
        }
      });
    })
    .catch(function (error) {
      status.textContent = "The viewer could not start (" + error + "). The lesson's text is beside it.";
    });

  // Asks the server, every half second, which version of the lesson it has; shows a new one
  // as soon as it is made, the errors of a lesson that no longer checks, or that it was removed.
  function watch(viewer, path) {
    let version = null;
    const errors = document.getElementById("watch-errors");
    function ask() {
      fetch(path, { cache: "no-store" })
        .then(function (response) { return response.json(); })
        .then(function (state) {
          const message = state.removed ? "This lesson was removed: its file was deleted." : state.errors;
          errors.hidden = !message;
          errors.textContent = message || "";
          if (version !== null && state.version !== version && !state.removed) {
            const next = new URL(canvas.dataset.recording, window.location.href);
            next.searchParams.set("v", state.version);
            viewer.remove_receiver(recording);
            recording = next.href;
            recordingId = null;
            viewer.add_receiver(recording);
            refreshText();
          }
          version = state.version;
        })
        .catch(function () {})
        .finally(function () { window.setTimeout(ask, 500); });
    }
    ask();
  }

  // The lesson's text, from the new page.
  function refreshText() {
    fetch(window.location.href, { cache: "no-store" })
      .then(function (response) { return response.text(); })
      .then(function (html) {
        const page = new DOMParser().parseFromString(html, "text/html");
        // The title may have changed: the heading, and the tab.
        document.title = page.title;
        for (const selector of ["#text", ".stepbar ol", "body > header h1"]) {
          const fresh = page.querySelector(selector);
          const old = document.querySelector(selector);
          if (fresh && old) old.replaceWith(fresh);
        }
        text = document.getElementById("text");
        steps = readSteps();
        show(Math.min(Math.max(current, 0), steps.length - 1), "follow", false);
      })
      .catch(function () {});
  }
})();
"##;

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
