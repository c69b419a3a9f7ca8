//! Markdown → text for a terminal: headings, emphasis, lists, code and tables, wrapped to a
//! width, styled with ANSI escapes when asked to, plain otherwise.

use std::sync::LazyLock;

use crossterm::style::{Attribute, Color, SetAttribute, SetForegroundColor};
use pulldown_cmark::{Event, HeadingLevel, Options, Parser, Tag, TagEnd};

/// When to use colour: also the command line's `--color`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum ColorChoice {
    /// When the output is a terminal and `NO_COLOR` is not set.
    #[default]
    Auto,
    /// Always.
    Always,
    /// Never.
    Never,
}

impl ColorChoice {
    /// Whether to colour what goes to a stream, given whether the stream is a terminal.
    #[must_use]
    pub fn enabled(self, is_terminal: bool) -> bool {
        match self {
            Self::Always => true,
            Self::Never => false,
            Self::Auto => is_terminal && std::env::var_os("NO_COLOR").is_none(),
        }
    }
}

// The styles, as crossterm writes them, kept as text: the renderer's stack of styles is a list
// of strings to print before a piece of text.
static BOLD: LazyLock<String> = LazyLock::new(|| SetAttribute(Attribute::Bold).to_string());
static ITALIC: LazyLock<String> = LazyLock::new(|| SetAttribute(Attribute::Italic).to_string());
static CODE: LazyLock<String> = LazyLock::new(|| SetForegroundColor(Color::DarkCyan).to_string());
static HEADING: LazyLock<String> =
    LazyLock::new(|| format!("{}{}", SetAttribute(Attribute::Bold), SetAttribute(Attribute::Underlined)));
static RESET: LazyLock<String> = LazyLock::new(|| SetAttribute(Attribute::Reset).to_string());

/// Renders `markdown` for a terminal `width` columns wide.
#[must_use]
pub fn render(markdown: &str, width: usize, color: bool) -> String {
    let mut out = Renderer { width: width.max(20), color, ..Renderer::default() };
    for event in Parser::new_ext(markdown, Options::ENABLE_TABLES) {
        out.event(event);
    }
    out.flush_line();
    out.text.trim_end().to_owned() + "\n"
}

#[derive(Default)]
struct Renderer {
    width: usize,
    color: bool,
    text: String,
    /// The paragraph being gathered: runs of text, each with the styles it is written in.
    runs: Vec<(String, String)>,
    /// The open styles, as escape sequences.
    styles: Vec<&'static str>,
    /// The open lists: the next number of a numbered one, `None` for bullets.
    lists: Vec<Option<u64>>,
    /// The marker of the list item being started.
    marker: Option<String>,
    in_code_block: bool,
    /// The table being gathered: its rows of cells, the first the head.
    table: Option<Vec<Vec<String>>>,
}

/// A word to wrap: pieces of text, each with its style.
type Word = Vec<(String, String)>;

impl Renderer {
    fn run(&mut self, text: &str) {
        if let Some(cell) = self.table.as_mut().and_then(|rows| rows.last_mut()).and_then(|row| row.last_mut()) {
            cell.push_str(text);
            return;
        }
        let style = if self.color { self.styles.concat() } else { String::new() };
        self.runs.push((text.to_owned(), style));
    }

    fn event(&mut self, event: Event<'_>) {
        match event {
            Event::Start(tag) => self.start(tag),
            Event::End(tag) => self.end(tag),
            Event::Text(text) if self.in_code_block => {
                for line in text.lines() {
                    let indent = "    ".repeat(self.lists.len() + 1);
                    let styled = if self.color { format!("{}{line}{}", *CODE, *RESET) } else { line.to_owned() };
                    self.text.push_str(&format!("{indent}{styled}\n"));
                }
            }
            Event::Text(text) | Event::InlineMath(text) | Event::DisplayMath(text) => self.run(&text),
            Event::Html(text) | Event::InlineHtml(text) => self.run(&text),
            Event::Code(code) => {
                self.styles.push(&CODE);
                self.run(&code);
                self.styles.pop();
            }
            Event::SoftBreak => self.run(" "),
            Event::HardBreak => self.flush_line(),
            Event::Rule => {
                self.flush_line();
                self.text.push_str(&"─".repeat(self.width.min(60)));
                self.text.push_str("\n\n");
            }
            Event::FootnoteReference(_) | Event::TaskListMarker(_) => {}
        }
    }

    fn start(&mut self, tag: Tag<'_>) {
        match tag {
            Tag::Heading { .. } => {
                self.flush_line();
                self.styles.push(&HEADING);
            }
            Tag::Emphasis => self.styles.push(&ITALIC),
            Tag::Strong => self.styles.push(&BOLD),
            Tag::List(start) => {
                self.flush_line();
                self.lists.push(start);
            }
            Tag::Item => {
                self.flush_line();
                let marker = match self.lists.last_mut() {
                    Some(Some(n)) => {
                        *n += 1;
                        format!("{}. ", *n - 1)
                    }
                    _ => "• ".to_owned(),
                };
                self.marker = Some(marker);
            }
            Tag::CodeBlock(_) => {
                self.flush_line();
                self.in_code_block = true;
            }
            Tag::Table(_) => {
                self.flush_line();
                self.table = Some(Vec::new());
            }
            Tag::TableHead | Tag::TableRow => self.table.get_or_insert_with(Vec::new).push(Vec::new()),
            Tag::TableCell => {
                if let Some(row) = self.table.as_mut().and_then(|rows| rows.last_mut()) {
                    row.push(String::new());
                }
            }
            _ => {}
        }
    }

    fn end(&mut self, tag: TagEnd) {
        match tag {
            TagEnd::Heading(level) => {
                self.styles.pop();
                let length = self.runs.iter().map(|(t, _)| t.chars().count()).sum::<usize>().min(self.width);
                self.flush_line();
                if !self.color {
                    let rule = if level == HeadingLevel::H1 { "═" } else { "─" };
                    self.text.push_str(&rule.repeat(length));
                    self.text.push('\n');
                }
                self.text.push('\n');
            }
            TagEnd::Emphasis | TagEnd::Strong => {
                self.styles.pop();
            }
            TagEnd::Paragraph => {
                self.flush_line();
                if self.lists.is_empty() {
                    self.text.push('\n');
                }
            }
            TagEnd::Item => self.flush_line(),
            TagEnd::List(_) => {
                self.flush_line();
                self.lists.pop();
                if self.lists.is_empty() {
                    self.text.push('\n');
                }
            }
            TagEnd::CodeBlock => {
                self.in_code_block = false;
                self.text.push('\n');
            }
            TagEnd::Table => {
                let rows = self.table.take().unwrap_or_default();
                self.table_text(&rows);
            }
            _ => {}
        }
    }

    /// A table, its columns aligned: the head, a rule, then the rows.
    fn table_text(&mut self, rows: &[Vec<String>]) {
        let columns = rows.iter().map(Vec::len).max().unwrap_or(0);
        let widths: Vec<usize> = (0..columns)
            .map(|c| {
                rows.iter().filter_map(|row| row.get(c)).map(|cell| cell.trim().chars().count()).max().unwrap_or(0)
            })
            .collect();
        let indent = "  ".repeat(self.lists.len());
        for (index, row) in rows.iter().enumerate() {
            let cells: Vec<String> = widths
                .iter()
                .enumerate()
                .map(|(c, &width)| format!("{:<width$}", row.get(c).map_or("", |cell| cell.trim())))
                .collect();
            let line = cells.join(" │ ");
            let line = if index == 0 && self.color { format!("{}{}{}", *BOLD, line.trim_end(), *RESET) } else { line };
            self.text.push_str(&format!("{indent}{}\n", line.trim_end()));
            if index == 0 {
                let rule: Vec<String> = widths.iter().map(|&w| "─".repeat(w)).collect();
                self.text.push_str(&format!("{indent}{}\n", rule.join("─┼─")));
            }
        }
        self.text.push('\n');
    }

    /// The gathered runs as words: split at white space, a word keeping the styles of its parts
    /// (`**bold**,` is one word, bold then plain).
    fn words(&mut self) -> Vec<Word> {
        let mut words: Vec<Word> = Vec::new();
        let mut current: Word = Vec::new();
        for (text, style) in std::mem::take(&mut self.runs) {
            for c in text.chars() {
                if c.is_whitespace() {
                    if !current.is_empty() {
                        words.push(std::mem::take(&mut current));
                    }
                    continue;
                }
                match current.last_mut() {
                    Some((piece, piece_style)) if *piece_style == style => piece.push(c),
                    _ => current.push((c.to_string(), style.clone())),
                }
            }
        }
        if !current.is_empty() {
            words.push(current);
        }
        words
    }

    /// Writes the gathered paragraph, wrapped to the width under the list's indentation.
    fn flush_line(&mut self) {
        let words = self.words();
        let indent = "  ".repeat(self.lists.len().saturating_sub(1));
        let marker = self.marker.take();
        if words.is_empty() {
            if let Some(marker) = marker {
                self.text.push_str(&format!("{indent}{}\n", marker.trim_end()));
            }
            return;
        }
        let hanging = " ".repeat(marker.as_ref().map_or(0, |m| m.chars().count()));
        let mut line = format!("{indent}{}", marker.as_deref().unwrap_or(""));
        let mut length = line.chars().count();
        let start_length = length;
        for word in words {
            let word_length: usize = word.iter().map(|(piece, _)| piece.chars().count()).sum();
            if length > start_length && length + 1 + word_length > self.width {
                self.text.push_str(&line);
                self.text.push('\n');
                line = format!("{indent}{hanging}");
                length = line.chars().count();
            } else if length > start_length {
                line.push(' ');
                length += 1;
            }
            for (piece, style) in word {
                if style.is_empty() {
                    line.push_str(&piece);
                } else {
                    line.push_str(&format!("{style}{piece}{}", *RESET));
                }
            }
            length += word_length;
        }
        self.text.push_str(&line);
        self.text.push('\n');
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headings_paragraphs_and_lists() {
        let text = render("## Step 1: Turn\n\nA **bold** claim, and *more*.\n\n- one\n- two `code`\n", 40, false);
        assert_eq!(text, "Step 1: Turn\n────────────\n\nA bold claim, and more.\n\n• one\n• two code\n");
    }

    #[test]
    fn paragraphs_wrap_at_the_width() {
        let text = render("one two three four five six seven eight nine ten", 20, false);
        assert_eq!(text, "one two three four\nfive six seven eight\nnine ten\n");
    }

    #[test]
    fn tables_keep_their_columns() {
        let text = render(
            "Before.\n\n| sequence | angles |\n|---|---|\n| xyz | (30°, 45°, 60°) |\n| zxz | (10°, 20°, 30°) |\n",
            60,
            false,
        );
        assert_eq!(
            text,
            "Before.\n\nsequence │ angles\n─────────┼────────────────\nxyz      │ (30°, 45°, 60°)\nzxz      │ (10°, 20°, 30°)\n"
        );
    }

    #[test]
    fn colour_is_escapes() {
        let text = render("**bold**", 40, true);
        assert_eq!(text, format!("{}bold{}\n", *BOLD, *RESET));
    }
}
