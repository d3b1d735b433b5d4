//! Finding the line of a dotted key in case text.

use super::Override;
use crate::error::InputError;
use serde::Deserialize;

/// Fills in the line of an error's key from the case text, unless the error
/// has one or an override gave the key's value (it is not in the file).
pub fn locate(mut e: InputError, text: &str, overrides: &[Override]) -> InputError {
    if let (None, Some(key)) = (e.line, &e.key) {
        if !overrides.iter().any(|o| o.covers(key)) {
            e.line = locate_line(text, key);
        }
    }
    e
}

pub(super) fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// The line of a dotted key (`structure.segment.3.mass_per_length`, entries
/// counted from 1) in TOML text: where the key is written, or for an
/// `[[array]]` entry its header.
pub fn locate_line(text: &str, key: &str) -> Option<usize> {
    let parts: Vec<&str> = key.split('.').collect();
    read_located(text)?.find(&parts).map(|at| line_of(text, at))
}

/// TOML read for where its keys are written: each key with its byte span,
/// each array entry with its own.
enum Located {
    Value,
    Table(Vec<(toml::Spanned<String>, Located)>),
    Array(Vec<toml::Spanned<Located>>),
}

impl Located {
    /// The byte offset of a dotted path (entries counted from 1).
    fn find(&self, parts: &[&str]) -> Option<usize> {
        let (head, rest) = parts.split_first()?;
        let (at, next) = match self {
            Located::Table(entries) => {
                let (k, v) = entries.iter().find(|(k, _)| k.get_ref() == head)?;
                (k.span().start, v)
            }
            Located::Array(items) => {
                let item = items.get(head.parse::<usize>().ok()?.checked_sub(1)?)?;
                (item.span().start, item.get_ref())
            }
            Located::Value => return None,
        };
        if rest.is_empty() {
            Some(at)
        } else {
            next.find(rest)
        }
    }
}

impl<'de> Deserialize<'de> for Located {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visit;
        impl<'de> serde::de::Visitor<'de> for Visit {
            type Value = Located;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a TOML value")
            }
            fn visit_bool<E>(self, _: bool) -> Result<Located, E> {
                Ok(Located::Value)
            }
            fn visit_i64<E>(self, _: i64) -> Result<Located, E> {
                Ok(Located::Value)
            }
            fn visit_u64<E>(self, _: u64) -> Result<Located, E> {
                Ok(Located::Value)
            }
            fn visit_f64<E>(self, _: f64) -> Result<Located, E> {
                Ok(Located::Value)
            }
            fn visit_str<E>(self, _: &str) -> Result<Located, E> {
                Ok(Located::Value)
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut m: A,
            ) -> Result<Located, A::Error> {
                let mut entries = Vec::new();
                while let Some(entry) = m.next_entry()? {
                    entries.push(entry);
                }
                Ok(Located::Table(entries))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut s: A,
            ) -> Result<Located, A::Error> {
                let mut items = Vec::new();
                while let Some(item) = s.next_element()? {
                    items.push(item);
                }
                Ok(Located::Array(items))
            }
        }
        d.deserialize_any(Visit)
    }
}

/// Reads TOML text with spans. A datetime (never a case value) cannot be read
/// so: each is blanked to a number of the same width, which keeps every
/// offset, and the text read again.
fn read_located(text: &str) -> Option<Located> {
    let mut text = std::borrow::Cow::Borrowed(text);
    for _ in 0..64 {
        match toml::from_str(&text) {
            Ok(located) => return Some(located),
            Err(e) => {
                let span = e.span()?;
                let value = text.get(span.clone())?;
                if value.contains('\n') || value.trim() == "0" {
                    return None;
                }
                let blank = format!("{:<1$}", 0, value.len());
                text.to_mut().replace_range(span, &blank);
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_located_where_they_are_written() {
        let text = "title = \"\"\"a\n[air]\ndensity = 1\n\"\"\"\nwhen = 1979-05-27\n\
                    [structure]\nsection = { ei = -1, gj = 2 }\nroot.x = 3\n\
                    [[structure.segment]]\nfrom = 0\n[[structure.segment]]\n\"from\" = 1\n\
                    [air]\ndensity = 2\n";
        for (key, line) in [
            ("air.density", 14),
            ("structure.section.ei", 7),
            ("structure.root.x", 8),
            ("structure.segment.2", 11),
            ("structure.segment.2.from", 12),
            ("when", 5),
        ] {
            assert_eq!(locate_line(text, key), Some(line), "{key}");
        }
        assert_eq!(locate_line(text, "structure.segment.3"), None);
        assert_eq!(locate_line(text, "--states"), None);
    }

    #[test]
    fn a_key_in_an_inline_table_is_on_its_own_line() {
        // Inline tables in a multi-line array: each key is found on the
        // line it is written, not on the line of the array's name.
        let text = "[structure]\nkind = \"wing\"\nsegment = [\n  { from = 0, to = 1 },\n\n  \
                    { from = 1, chord = 0.2 },\n]\nsection = { ei = 1, gj = 2 }\n";
        assert_eq!(locate_line(text, "structure.segment.1.to"), Some(4));
        assert_eq!(locate_line(text, "structure.segment.2"), Some(6));
        assert_eq!(locate_line(text, "structure.segment.2.chord"), Some(6));
        assert_eq!(locate_line(text, "structure.section.gj"), Some(8));
        assert_eq!(locate_line(text, "structure.section.j"), None);
        // A value has no keys inside it.
        assert_eq!(locate_line(text, "structure.kind.x"), None);
    }

    #[test]
    fn lines_after_a_multi_line_string_are_counted() {
        // Literal and basic multi-line strings, one holding text that looks
        // like a key: the lines inside count, the look-alike key does not.
        let text = "title = '''\nline one\nchord = 9\n'''\nnote = \"\"\"\n\\\n  x\"\"\"\n\
                    [structure]\n\nchord = 0.5\n";
        assert_eq!(locate_line(text, "chord"), None);
        assert_eq!(locate_line(text, "note"), Some(5));
        assert_eq!(locate_line(text, "structure.chord"), Some(10));
    }

    #[test]
    fn invalid_toml_has_no_lines() {
        assert_eq!(locate_line("[air\ndensity = 1\n", "air.density"), None);
    }

    #[test]
    fn line_of_counts_newlines_before_the_offset() {
        assert_eq!(line_of("a\nb\nc", 0), 1);
        assert_eq!(line_of("a\nb\nc", 2), 2);
        assert_eq!(line_of("a\nb\nc", 4), 3);
        // An offset past the end is the last line.
        assert_eq!(line_of("a\nb", 99), 2);
    }
}
