//! The pages of the site, its style sheet and its one script.

use std::fmt::Write as _;

use pulldown_cmark::{Event, HeadingLevel, Options, Parser, Tag, TagEnd};
use pulldown_cmark_escape::escape_html;

use super::{CONTENT_SECURITY_POLICY, CourseLesson, SiteOptions};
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
         viewer, here in the browser: nothing to install. Below each viewer is the lesson's text, \
         step by step.</p>\n</header>\n<main>\n<ol class=\"course\">\n",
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
    let viewer = super::viewer_dir();
    let mut out = head(&model.title, "../");
    let watch = if options.watch { format!(" data-watch=\"/__watch/{stem}.json\"") } else { String::new() };
    let _ = write!(
        out,
        "<body class=\"lesson\">\n<header>\n{nav}<h1><span class=\"number\">Lesson {number}</span> {title}</h1>\n\
         <p class=\"downloads\">{steps}. Download the <a href=\"{stem}.rrd\" download>recording</a> \
         (for the Rerun viewer, <code>rerun {name}.rrd</code>) or the \
         <a href=\"{stem}.lesson\" download>lesson script</a>.</p>\n</header>\n\
         <section class=\"viewer\" aria-label=\"The lesson in the Rerun viewer\">\n\
         <canvas id=\"viewer\" data-recording=\"{stem}.rrd\" data-wasm=\"../{viewer}/re_viewer_bg.wasm\"{watch}></canvas>\n\
         <p id=\"viewer-status\" role=\"status\">Starting the viewer…</p>\n\
         <noscript><p>The viewer needs JavaScript. The lesson's text is below.</p></noscript>\n\
         </section>\n<p id=\"watch-errors\" role=\"alert\" hidden></p>\n\
         <article id=\"text\" class=\"text\">\n",
        nav = neighbours(lessons, index),
        number = number(lesson, index),
        title = escaped(&model.title),
        steps = count(model.last_step(), "step", "steps"),
    );
    for step in 0..model.steps.len() {
        let _ = write!(
            out,
            "<section class=\"step\" id=\"step-{step}\">\n{}</section>\n",
            markdown(&crate::output::narration::markdown(model, step))
        );
    }
    let _ = write!(
        out,
        "</article>\n<footer>{}</footer>\n<script src=\"../{viewer}/re_viewer.js\"></script>\n\
         <script src=\"../site.js\"></script>\n</body>\n</html>\n",
        neighbours(lessons, index),
        viewer = super::viewer_dir(),
    );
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
    let viewer = super::viewer_dir();
    let mut out = head(&lesson.title, "");
    let _ = write!(
        out,
        "<body class=\"lesson live\">\n<header>\n<h1><span class=\"number\">Live</span> {title}</h1>\n\
         <p>The viewer follows the presenter: each step appears here as it is shown.</p>\n</header>\n\
         <section class=\"viewer\" aria-label=\"The lesson in the Rerun viewer\">\n\
         <canvas id=\"viewer\" data-live=\"proxy\" data-wasm=\"{viewer}/re_viewer_bg.wasm\"></canvas>\n\
         <p id=\"viewer-status\" role=\"status\">Starting the viewer…</p>\n\
         <noscript><p>The viewer needs JavaScript.</p></noscript>\n</section>\n\
         <script src=\"{viewer}/re_viewer.js\"></script>\n<script src=\"site.js\"></script>\n</body>\n</html>\n",
        title = escaped(&lesson.title),
    );
    out
}

/// How the pages look: readable text, and a dark viewer, whose theme the labels read on.
pub(crate) const STYLE: &str = r#"/* quatlesson: the course's pages. */
:root { color-scheme: light; --ink: #1b1f24; --soft: #59636e; --line: #d0d7de; --accent: #0b63c5; }
* { box-sizing: border-box; }
body { margin: 0; font: 17px/1.55 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: var(--ink); background: #fbfbfc; }
header, main, article, footer, .neighbours, #watch-errors { max-width: 60rem; margin: 0 auto; padding: 0 1.25rem; }
header { padding-top: 1.25rem; }
h1 { font-size: 1.7rem; line-height: 1.25; margin: 0.6rem 0; }
h1 .number { display: block; font-size: 0.95rem; color: var(--soft); font-weight: 600; }
a { color: var(--accent); }
code { font: 0.92em ui-monospace, "SFMono-Regular", Menlo, Consolas, monospace; background: #eef1f4; padding: 0.05em 0.3em; border-radius: 4px; }
.course { list-style: none; padding: 0; }
.course > li { border-top: 1px solid var(--line); padding: 0.9rem 0; }
.course .number { color: var(--soft); font-variant-numeric: tabular-nums; margin-right: 0.4rem; }
.course .title { font-weight: 600; font-size: 1.1rem; }
.course .steps { color: var(--soft); margin-left: 0.5rem; white-space: nowrap; }
.course .summary { margin: 0.3rem 0; }
.course .asks { margin: 0.3rem 0 0; color: var(--soft); }
.course .questions { margin: 0.1rem 0; }
.viewer { position: relative; height: 72vh; min-height: 26rem; margin: 0.75rem 0; background: #0d1011; }
.viewer canvas { position: absolute; inset: 0; width: 100%; height: 100%; }
#viewer-status { position: absolute; top: 45%; width: 100%; text-align: center; color: #cad8de; margin: 0; }
#watch-errors { white-space: pre-wrap; font: 0.9rem ui-monospace, monospace; background: #fff1f0; border: 1px solid #f0b5b0; padding: 0.75rem; }
.text .step { border-top: 1px solid var(--line); padding-top: 0.25rem; }
.text blockquote { border-left: 4px solid var(--accent); margin: 0.75rem 0; padding: 0.1rem 0.9rem; background: #f1f6fd; }
.text table { border-collapse: collapse; margin: 0.75rem 0; }
.text th, .text td { border: 1px solid var(--line); padding: 0.25rem 0.6rem; text-align: left; }
footer { color: var(--soft); font-size: 0.9rem; padding-top: 1.5rem; padding-bottom: 2rem; }
@media print { .viewer, .neighbours, #watch-errors { display: none; } body { background: white; } }
"#;

/// The pages' one script: it starts the official web viewer on the lesson's recording and, when
/// the server watches the lesson, loads each new recording as it is made. It asks nothing of
/// any origin but its own.
pub(crate) const SCRIPT: &str = r#"// quatlesson: starts the official Rerun web viewer on this page's recording.
"use strict";
(function () {
  const canvas = document.getElementById("viewer");
  if (!canvas) {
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
      const handle = new wasm_bindgen.WebHandle({
        url: [recording],
        hide_welcome_screen: true,
        enable_history: false,
        // The light theme, as the page is: the web viewer 0.36.3 takes the system's theme on a
        // browser's first visit whatever it is asked, so the labels' colours read on both.
        theme: query.get("theme") || "light",
        render_backend: query.get("renderer") || undefined,
      });
      return handle.start(canvas).then(function () {
        window.quatlesson = { handle: handle, recording: function () { return recording; } };
        status.hidden = true;
        if (canvas.dataset.watch) {
          watch(handle, canvas.dataset.watch);
        }
      });
    })
    .catch(function (error) {
      status.textContent = "The viewer could not start (" + error + "). The lesson's text is below.";
    });

  // Asks the server, every half second, which version of the lesson it has; shows a new one
  // as soon as it is made, or the errors of a lesson that no longer checks.
  function watch(handle, path) {
    let version = null;
    const errors = document.getElementById("watch-errors");
    function ask() {
      fetch(path, { cache: "no-store" })
        .then(function (response) { return response.json(); })
        .then(function (state) {
          errors.hidden = !state.errors;
          errors.textContent = state.errors || "";
          if (version !== null && state.version !== version) {
            const next = new URL(canvas.dataset.recording, window.location.href);
            next.searchParams.set("v", state.version);
            handle.remove_receiver(recording);
            recording = next.href;
            handle.add_receiver(recording);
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
        const text = page.getElementById("text");
        if (text) {
          document.getElementById("text").replaceWith(text);
        }
      })
      .catch(function () {});
  }
})();
"#;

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
