//! A small XML reader: just enough of XML 1.0 for URDF files.
//!
//! It builds a tree of elements with their attributes and ignores character data (URDF keeps
//! everything it means in attributes). It understands the XML declaration and processing
//! instructions, comments, CDATA sections, a DOCTYPE (skipped, internal subset included),
//! single- and double-quoted attributes, the five predefined entities and character references
//! (`&#38;`, `&#x26;`). It checks that tags nest and match, that attribute names are not repeated
//! and that there is one root element. It does not expand DTD-defined entities or resolve
//! namespaces (a prefixed name such as `xacro:macro` is kept as written).
//!
//! Written here rather than taken from a crate because the lean package has a size budget
//! (150 KiB of gzipped wasm) that a general XML parser would use up; URDF needs only this.
//! The reader is iterative (no recursion), and nesting is limited to [`MAX_XML_DEPTH`] levels, so
//! no input can overflow the stack.

use crate::error::{Error, Result};

/// Deepest element nesting accepted (URDF files nest 4 or 5 levels).
pub const MAX_XML_DEPTH: usize = 64;

/// Most attributes accepted on one element (URDF's have at most 6, on `<inertia>`): each new one
/// is compared with every earlier one, so the cap keeps a hostile element from taking quadratic
/// time.
pub const MAX_XML_ATTRIBUTES: usize = 64;

/// An element: its name, attributes in document order, child elements, and the line it starts on.
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    pub name: String,
    pub attributes: Vec<(String, String)>,
    pub children: Vec<Element>,
    /// 1-based line of the element's `<`.
    pub line: usize,
}

impl Element {
    /// The value of attribute `name`, if present.
    pub fn attribute(&self, name: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    /// The child elements called `name`, in document order.
    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }

    /// The first child element called `name`.
    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }
}

/// Reads `text` as an XML document and returns its root element. Errors name the line and what
/// is wrong (`line 12: expected '>' to close </joint>, found the end of the file: is it cut off?`),
/// under the argument `arg`.
pub fn parse(arg: &str, text: &str) -> Result<Element> {
    Reader {
        arg,
        text: text.as_bytes(),
        src: text,
        at: 0,
        line: 1,
    }
    .document()
}

struct Reader<'a> {
    arg: &'a str,
    text: &'a [u8],
    src: &'a str,
    at: usize,
    line: usize,
}

/// Characters an editor shows as nothing or as a blank: the controls, Unicode's spaces other
/// than ' ', the soft hyphen, the zero-width and direction marks, the line and paragraph
/// separators, the word joiner and invisible operators, and the byte order mark (a second file's,
/// say, pasted after the first).
fn invisible(c: char) -> bool {
    matches!(c, '\0'..='\u{1f}' | '\u{7f}'..='\u{a0}' | '\u{ad}' | '\u{1680}' | '\u{2000}'..='\u{200f}' | '\u{2028}'..='\u{202f}' | '\u{205f}'..='\u{2064}' | '\u{3000}' | '\u{feff}')
}

fn is_name_char(b: u8) -> bool {
    b.is_ascii_alphanumeric() || matches!(b, b'_' | b':' | b'-' | b'.') || b >= 0x80
}

impl<'a> Reader<'a> {
    /// An error at the reader's line. (The messages of a file that ends too soon say so
    /// themselves: "is cut off", "found the end of the file: is it cut off?".)
    fn error(&self, what: impl std::fmt::Display) -> Error {
        Error::new(self.arg, format!("line {}: {what}", self.line))
    }

    fn starts_with(&self, s: &str) -> bool {
        self.text[self.at..].starts_with(s.as_bytes())
    }

    /// Moves on by `n` bytes, counting lines.
    fn advance(&mut self, n: usize) {
        let end = (self.at + n).min(self.text.len());
        self.line += self.text[self.at..end]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        self.at = end;
    }

    /// Skips past the next `end` (e.g. `-->`); `what` names the construct for the error.
    fn skip_past(&mut self, end: &str, what: &str) -> Result<()> {
        match find(&self.text[self.at..], end.as_bytes()) {
            Some(i) => {
                self.advance(i + end.len());
                Ok(())
            }
            None => Err(self.unclosed(what, end)),
        }
    }

    /// `what` (a comment, a DOCTYPE, ...) is still open at the end of the file.
    fn unclosed(&self, what: &str, end: &str) -> Error {
        self.error(format!(
            "{what} is not closed with '{end}' before the end of the file: is it cut off?"
        ))
    }

    fn skip_space(&mut self) {
        while self.at < self.text.len() && self.text[self.at].is_ascii_whitespace() {
            self.advance(1);
        }
    }

    fn name(&mut self) -> Result<String> {
        let start = self.at;
        while self.at < self.text.len() && is_name_char(self.text[self.at]) {
            self.at += 1;
        }
        if self.at == start {
            return Err(self.error(format!("expected a name, found {}", self.found())));
        }
        Ok(self.src[start..self.at].to_string())
    }

    /// What is at the cursor, for messages.
    fn found(&self) -> String {
        match self.src[self.at..].chars().next() {
            None => "the end of the file: is it cut off?".to_string(),
            Some('\t') => "a tab".to_string(),
            Some('\n' | '\r') => "a line break".to_string(),
            // a NUL after </robot>, say, which an editor does not show
            Some(c) if invisible(c) => format!("an invisible character (code {})", c as u32),
            Some(c) => format!("'{c}'"),
        }
    }

    /// "text outside the root element", at that text's first character (its line, and what it is).
    fn stray_text(&mut self) -> Error {
        self.skip_space();
        self.error(format!("text outside the root element: {}", self.found()))
    }

    /// Skips a comment, processing instruction, CDATA section or DOCTYPE at the cursor, if there
    /// is one; true if it did.
    fn skip_markup(&mut self) -> Result<bool> {
        // the file ends within the opening of a comment, CDATA section or DOCTYPE ("<!-", "<![CD")
        let rest = &self.text[self.at..];
        if rest.starts_with(b"<!")
            && ["<!--", "<![CDATA[", "<!DOCTYPE"]
                .iter()
                .any(|m| m.len() > rest.len() && m.as_bytes().starts_with(rest))
        {
            return Err(self.unclosed("a '<!' construct", ">"));
        }
        if self.starts_with("<!--") {
            self.skip_past("-->", "a comment")?;
        } else if self.starts_with("<?") {
            self.skip_past("?>", "a processing instruction")?;
        } else if self.starts_with("<![CDATA[") {
            self.skip_past("]]>", "a CDATA section")?;
        } else if self.starts_with("<!DOCTYPE") {
            // skip to the '>' that closes it, past an internal subset in [ ... ]
            let mut depth = 0usize;
            loop {
                match self.text.get(self.at) {
                    None => return Err(self.unclosed("a DOCTYPE", ">")),
                    Some(b'[') => depth += 1,
                    Some(b']') => depth = depth.saturating_sub(1),
                    Some(b'>') if depth == 0 => break,
                    _ => {}
                }
                self.advance(1);
            }
            self.advance(1);
        } else {
            return Ok(false);
        }
        Ok(true)
    }

    fn document(mut self) -> Result<Element> {
        if self.starts_with("\u{feff}") {
            self.at += 3;
        }
        let mut open: Vec<Element> = Vec::new();
        let mut root: Option<Element> = None;
        loop {
            // character data between tags is skipped (it must not hold a stray '<' or '&' error:
            // URDF ignores it, and so do we)
            match find(&self.text[self.at..], b"<") {
                Some(i) => {
                    if open.is_empty()
                        && !self.text[self.at..self.at + i]
                            .iter()
                            .all(u8::is_ascii_whitespace)
                    {
                        return Err(self.stray_text());
                    }
                    self.advance(i)
                }
                None => {
                    if let Some(e) = open.last() {
                        return Err(self.error(format!(
                            "<{}> (line {}) is not closed before the end of the file",
                            e.name, e.line
                        )));
                    }
                    if !self.text[self.at..].iter().all(u8::is_ascii_whitespace) {
                        return Err(self.stray_text());
                    }
                    break;
                }
            }
            if self.skip_markup()? {
                continue;
            }
            if self.starts_with("</") {
                self.advance(2);
                let name = self.name()?;
                self.skip_space();
                self.expect_close(&name)?;
                let Some(e) = open.pop() else {
                    return Err(self.error(format!("</{name}> closes nothing")));
                };
                if e.name != name {
                    return Err(self.error(format!(
                        "</{name}> closes <{}> (line {}): tags must nest",
                        e.name, e.line
                    )));
                }
                self.attach(e, &mut open, &mut root)?;
                continue;
            }
            // a start tag
            let line = self.line;
            self.advance(1);
            let name = self.name()?;
            let mut e = Element {
                name,
                attributes: Vec::new(),
                children: Vec::new(),
                line,
            };
            let empty = self.attributes(&mut e)?;
            if empty {
                self.attach(e, &mut open, &mut root)?;
            } else {
                if open.len() >= MAX_XML_DEPTH {
                    return Err(
                        self.error(format!("elements nest deeper than {MAX_XML_DEPTH} levels"))
                    );
                }
                open.push(e);
            }
        }
        root.ok_or_else(|| Error::new(self.arg, "no XML element in the text (is it empty?)"))
    }

    fn expect_close(&mut self, name: &str) -> Result<()> {
        if self.text.get(self.at) != Some(&b'>') {
            return Err(self.error(format!(
                "expected '>' to close </{name}>, found {}",
                self.found()
            )));
        }
        self.advance(1);
        Ok(())
    }

    /// A finished element goes into its parent, or becomes the root.
    fn attach(&self, e: Element, open: &mut [Element], root: &mut Option<Element>) -> Result<()> {
        match open.last_mut() {
            Some(parent) => parent.children.push(e),
            None if root.is_some() => {
                return Err(self.error(format!(
                    "a second root element <{}>: a document has one",
                    e.name
                )))
            }
            None => *root = Some(e),
        }
        Ok(())
    }

    /// Reads the attributes of a start tag up to its `>` or `/>`; true for `/>`.
    fn attributes(&mut self, e: &mut Element) -> Result<bool> {
        loop {
            self.skip_space();
            if self.starts_with("/>") {
                self.advance(2);
                return Ok(true);
            }
            if self.starts_with(">") {
                self.advance(1);
                return Ok(false);
            }
            // nothing left, or one character that is not '>' (a '/' without its '>', say); later
            // ends say so through `found`
            if self.at + 1 >= self.text.len() {
                return Err(self.error(format!("<{}> is cut off: the file ends inside it", e.name)));
            }
            let name = self.name()?;
            self.skip_space();
            // name = "value" (or 'value'): one message for a missing '=' and a missing quote,
            // naming what is there instead
            let equals = self.text.get(self.at) == Some(&b'=');
            if equals {
                self.advance(1);
                self.skip_space();
            }
            let quote = match self.text.get(self.at) {
                Some(&q) if equals && (q == b'"' || q == b'\'') => q,
                _ => {
                    return Err(self.error(format!(
                        "<{}>: attribute {name} needs '=' and a quoted value, found {}",
                        e.name,
                        self.found()
                    )))
                }
            };
            self.advance(1);
            let Some(len) = self.text[self.at..].iter().position(|&b| b == quote) else {
                return Err(self.error(format!(
                    "<{}>: the value of {name} has no closing quote: is the file cut off?",
                    e.name
                )));
            };
            let raw = &self.src[self.at..self.at + len];
            if raw.contains('<') {
                return Err(self.error(format!("<{}>: the value of {name} contains '<'", e.name)));
            }
            let value = self.unescape(raw)?;
            self.advance(len + 1);
            if e.attributes.len() >= MAX_XML_ATTRIBUTES {
                // a plain message (formatted, it cost the lean wasm 14 B more); its number is the
                // constant's, which the assertion below keeps so
                const _: () = assert!(MAX_XML_ATTRIBUTES == 64);
                return Err(self.error("an element has more than 64 attributes"));
            }
            if e.attribute(&name).is_some() {
                return Err(self.error(format!("<{}>: attribute {name} is given twice", e.name)));
            }
            e.attributes.push((name, value));
        }
    }

    /// Replaces the predefined entities and character references in an attribute value.
    fn unescape(&self, raw: &str) -> Result<String> {
        if !raw.contains('&') {
            return Ok(raw.to_string());
        }
        let mut out = String::with_capacity(raw.len());
        let mut rest = raw;
        while let Some(i) = rest.find('&') {
            out.push_str(&rest[..i]);
            rest = &rest[i + 1..];
            let Some(end) = rest.find(';') else {
                return Err(self.error("'&' starts no entity (write &amp; for a literal '&')"));
            };
            let entity = &rest[..end];
            let c = match entity {
                "lt" => Some('<'),
                "gt" => Some('>'),
                "amp" => Some('&'),
                "quot" => Some('"'),
                "apos" => Some('\''),
                _ => entity
                    .strip_prefix("#x")
                    .map(|h| u32::from_str_radix(h, 16))
                    .or_else(|| entity.strip_prefix('#').map(|d| d.parse::<u32>()))
                    .and_then(|r| r.ok())
                    .and_then(char::from_u32),
            };
            match c {
                Some(c) => out.push(c),
                None => {
                    return Err(self.error(format!(
                        "unknown entity &{};",
                        entity.chars().take(20).collect::<String>()
                    )))
                }
            }
            rest = &rest[end + 1..];
        }
        out.push_str(rest);
        Ok(out)
    }
}

/// The first index of `needle` in `hay`.
fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).position(|w| w == needle)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_elements_attributes_and_skips_the_rest() {
        let text = "\u{feff}<?xml version=\"1.0\"?>\n<!DOCTYPE robot [ <!ENTITY x \"y\"> ]>\n<!-- c -->\n\
            <robot name='r&amp;d'>\n  <link name=\"a\"/>\n  <![CDATA[ <not> ]]>\n  text\n\
            <joint name=\"j\" type=\"fixed\"><parent link=\"a\" /><child link=\"&#x62;\"/></joint>\n</robot>\n";
        let r = parse("urdf", text).unwrap();
        assert_eq!(r.name, "robot");
        assert_eq!(r.attribute("name"), Some("r&d"));
        assert_eq!(r.children.len(), 2);
        let j = r.child("joint").unwrap();
        assert_eq!(j.line, 8);
        assert_eq!(j.child("child").unwrap().attribute("link"), Some("b"));
        assert_eq!(j.children_named("parent").count(), 1);
    }

    #[test]
    fn malformed_documents_are_refused_with_the_line() {
        let cases = [
            ("", "no XML element"),
            ("   ", "no XML element"),
            ("not xml at all", "text outside the root element"),
            ("<robot>", "is not closed before the end of the file"),
            ("<robot><link name=\"a\"></robot>", "closes <link>"),
            ("<robot></robot><robot/>", "a second root element"),
            ("<robot name=\"a\" name=\"b\"/>", "given twice"),
            (
                "<robot name=a/>",
                "attribute name needs '=' and a quoted value, found 'a'",
            ),
            (
                "<robot name\"a\"/>",
                "attribute name needs '=' and a quoted value, found '\"'",
            ),
            ("<robot name=\"a/>", "no closing quote"),
            (
                "<robot\n\n name=\"&bogus;\"/>",
                "line 3: unknown entity &bogus;",
            ),
            ("<robot><!-- open", "a comment is not closed"),
            ("<robot><link name=\"x\"", "cut off"),
            ("</robot>", "closes nothing"),
        ];
        for (text, want) in cases {
            let e = parse("urdf", text).unwrap_err();
            assert_eq!(e.arg, "urdf");
            assert!(e.message.contains(want), "{text:?}: {}", e.message);
        }
    }

    #[test]
    fn sixty_four_attributes_are_read_and_a_sixty_fifth_is_refused() {
        let element = |n: usize| {
            let attributes: String = (0..n).map(|i| format!(" a{i}=\"{i}\"")).collect();
            format!("<robot{attributes}/>")
        };
        let e = parse("urdf", &element(MAX_XML_ATTRIBUTES)).unwrap();
        assert_eq!(e.attributes.len(), 64);
        assert_eq!(e.attribute("a63"), Some("63"));
        let e = parse("urdf", &element(MAX_XML_ATTRIBUTES + 1)).unwrap_err();
        assert!(
            e.message.contains("more than 64 attributes"),
            "{}",
            e.message
        );
    }

    #[test]
    fn blanks_and_invisible_characters_are_named() {
        for (text, want) in [
            ("<robot></\trobot>", "expected a name, found a tab"),
            ("<robot></\r\nrobot>", "expected a name, found a line break"),
            ("<robot/>\u{200e}", "an invisible character (code 8206)"),
            ("<robot/>\u{ad}", "an invisible character (code 173)"),
            ("<robot/>\u{3000}", "an invisible character (code 12288)"),
            ("<robot/>\u{2029}", "an invisible character (code 8233)"),
            ("<robot/>\u{85}", "an invisible character (code 133)"),
            ("<robot/>x", "text outside the root element: 'x'"),
            ("<robot/>\u{e9}", "text outside the root element: '\u{e9}'"),
        ] {
            let e = parse("urdf", text).unwrap_err();
            assert!(e.message.contains(want), "{text:?}: {}", e.message);
        }
    }

    #[test]
    fn a_file_cut_anywhere_says_so() {
        // every cut of a small document inside its root element: the message says the file
        // ends too soon (it did not at a cut inside a closing tag: "found end of file")
        // (and every cut inside the declaration, DOCTYPE, comment, CDATA section and processing
        // instruction around and within it)
        let doc = "<?xml version=\"1.0\"?><!DOCTYPE robot [<!ENTITY e \"x\">]><robot name=\"r\"><!-- a --><link name=\"a\"/><![CDATA[c]]><?pi x?><joint name=\"j\" type=\"fixed\"></joint></robot>";
        for cut in 1..doc.len() {
            let e = parse("urdf", &doc[..cut]).unwrap_err();
            assert_eq!(e.arg, "urdf");
            // (a prolog that is complete but ends before the root: no element at all)
            let before_root =
                !doc[..cut].contains("<robot") && e.message.contains("no XML element");
            assert!(
                e.message.contains("cut off")
                    || e.message.contains("before the end of the file")
                    || before_root,
                "cut at {cut} ({:?}): {}",
                &doc[..cut],
                e.message
            );
        }
        assert_eq!(parse("urdf", doc).unwrap().name, "robot");
    }

    #[test]
    fn deep_nesting_is_refused_without_recursion() {
        let text = "<a>".repeat(100_000);
        let e = parse("urdf", &text).unwrap_err();
        assert!(e.message.contains("deeper than 64"), "{}", e.message);
        let ok = format!("{}{}", "<a>".repeat(64), "</a>".repeat(64));
        assert_eq!(parse("urdf", &ok).unwrap().name, "a");
    }
}
