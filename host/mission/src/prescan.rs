//! The pre-scan of a YAML file's raw text, before anything recursive runs:
//! the nesting limits, one document per file, and no anchors, aliases or
//! tags (the YAML loader refuses them too, with a less helpful message; the
//! billion-laughs alias bomb never gets expanded).
//!
//! Everything after this scan recurses once per level of nesting: the YAML
//! loader (yaml-rust2's `Parser::load`, under marked-yaml), serde's
//! deserialization of the task tree, the conversion into the model, and every
//! walk of the tree. On a 2 MiB thread, serde overflows the stack at a few
//! hundred levels of tasks (about 75 in a debug build) and the YAML loader at
//! a few thousand; a stack overflow aborts the process. So the depth is
//! measured here first, from the parser's event stream (an iterator, no
//! recursion), and a file nested too deeply is rejected with a located error
//! before it is loaded.

use yaml_rust2::parser::{Event, Parser};
use yaml_rust2::scanner::Marker;

/// The deepest task tree a mission or an alternative may have, in levels of
/// tasks: the root task is level 1, its subtasks level 2, and so on.
pub const MAX_TASK_DEPTH: usize = 64;

/// The deepest nesting of mappings and sequences any mission-folder file may
/// have (a tree of [`MAX_TASK_DEPTH`] levels uses about twice as many).
pub const MAX_YAML_DEPTH: usize = 256;

/// The deepest nesting of flow collections the YAML scanner reads
/// (yaml-rust2 counts them in a `u8`).
pub const MAX_FLOW_DEPTH: usize = 255;

/// A problem found by the scan: where, and what.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Found {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub col: usize,
    /// What is wrong.
    pub what: Problem,
}

/// What the scan found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Problem {
    /// A task at level `MAX_TASK_DEPTH + 1`, named `task` (empty if it has no
    /// `task:` field).
    Tasks {
        /// The first task beyond the limit.
        task: String,
    },
    /// A mapping or sequence at level `MAX_YAML_DEPTH + 1`.
    Yaml,
    /// Flow collections (`[..]`, `{..}`) nested deeper than the YAML
    /// scanner reads ([`MAX_FLOW_DEPTH`]).
    Flow,
    /// A second document (after `---`) begins here.
    SecondDocument,
    /// An anchor (`&name`) or an alias (`*name`).
    Anchor,
    /// A tag (`!!str`, `!custom`), written as found.
    Tag(String),
}

/// One open mapping or sequence of the event stream.
enum Frame {
    Mapping {
        /// Task level if this mapping is a task (`root`, or an item of a
        /// task's `subtasks`).
        task_level: Option<usize>,
        /// The key whose value comes next, when a value is expected.
        key: Option<String>,
    },
    Sequence {
        /// The task level of the items, when this is a task's `subtasks`.
        item_level: Option<usize>,
    },
}

/// A task found beyond the limit, waiting for its `task:` name.
struct Pending {
    /// Index of its mapping in the stack.
    frame: usize,
    at: Marker,
}

/// Scans `text` and returns, in document order, the first place nested
/// beyond [`MAX_TASK_DEPTH`] levels of tasks or [`MAX_YAML_DEPTH`] levels
/// of YAML, the start of a second document, an anchor, alias or tag.
/// A task's level follows `root:` and `subtasks:` from the top-level mapping.
/// A YAML syntax error ends the scan quietly: the loader reports it.
pub(crate) fn scan(text: &str) -> Option<Found> {
    let mut parser = Parser::new_from_str(text);
    let mut stack: Vec<Frame> = Vec::new();
    let mut pending: Option<Pending> = None;
    let mut documents = 0;
    let unnamed = |p: Pending| {
        Found::at(
            p.at,
            Problem::Tasks {
                task: String::new(),
            },
        )
    };
    loop {
        let (event, at) = match parser.next_token() {
            Ok(next) => next,
            // The scanner reads at most 255 nested flow collections (and
            // reads ahead while a flow key may still follow, so the events
            // of a task beyond MAX_TASK_DEPTH may never come).
            Err(e) if e.info() == "recursion limit exceeded" => {
                return Some(
                    pending.map_or_else(|| Found::at(*e.marker(), Problem::Flow), unnamed),
                );
            }
            Err(_) => return pending.map(unnamed),
        };
        if let Some(problem) = unsupported(&event) {
            return Some(pending.map_or_else(|| Found::at_property(text, at, problem), unnamed));
        }
        match event {
            Event::StreamEnd => return pending.map(unnamed),
            Event::DocumentEnd => {
                if let Some(p) = pending.take() {
                    return Some(unnamed(p));
                }
            }
            Event::DocumentStart => {
                documents += 1;
                if documents > 1 {
                    return Some(Found::at(at, Problem::SecondDocument));
                }
            }
            Event::MappingStart(..) | Event::SequenceStart(..) => {
                if stack.len() >= MAX_YAML_DEPTH {
                    return Some(pending.map_or_else(|| Found::at(at, Problem::Yaml), unnamed));
                }
                let level = child_task_level(&stack, matches!(event, Event::MappingStart(..)));
                take_value(&mut stack);
                if matches!(event, Event::MappingStart(..)) {
                    if let Some(level) = level
                        && level > MAX_TASK_DEPTH
                        && pending.is_none()
                    {
                        pending = Some(Pending {
                            frame: stack.len(),
                            at,
                        });
                    }
                    stack.push(Frame::Mapping {
                        task_level: level,
                        key: None,
                    });
                } else {
                    stack.push(Frame::Sequence { item_level: level });
                }
            }
            Event::MappingEnd | Event::SequenceEnd => {
                stack.pop();
                if let Some(p) = pending.take_if(|p| p.frame >= stack.len()) {
                    return Some(unnamed(p));
                }
            }
            Event::Scalar(value, ..) => {
                let in_pending = pending.as_ref().is_some_and(|p| p.frame + 1 == stack.len());
                match stack.last_mut() {
                    Some(Frame::Mapping { key: Some(key), .. }) if in_pending && key == "task" => {
                        return Some(Found::at(at, Problem::Tasks { task: value }));
                    }
                    Some(Frame::Mapping {
                        key: key @ None, ..
                    }) => *key = Some(value),
                    _ => take_value(&mut stack),
                }
            }
            Event::Alias(_) => take_value(&mut stack),
            Event::Nothing | Event::StreamStart => {}
        }
    }
}

/// The anchor, alias or tag an event carries, if any.
fn unsupported(event: &Event) -> Option<Problem> {
    let (anchor, tag) = match event {
        Event::Alias(_) => return Some(Problem::Anchor),
        Event::Scalar(_, _, anchor, tag)
        | Event::MappingStart(anchor, tag)
        | Event::SequenceStart(anchor, tag) => (*anchor, tag.as_ref()),
        _ => return None,
    };
    if anchor != 0 {
        return Some(Problem::Anchor);
    }
    tag.map(|t| Problem::Tag(format!("{}{}", t.handle, t.suffix)))
}

impl Found {
    fn at(marker: Marker, what: Problem) -> Self {
        Found {
            line: marker.line(),
            col: marker.col() + 1,
            what,
        }
    }

    /// An anchor or a tag, located at its `&` or `!` rather than at the node
    /// it precedes (the parser's marker) when both are on one line.
    fn at_property(text: &str, marker: Marker, what: Problem) -> Self {
        let mut found = Self::at(marker, what);
        let sigil = match &found.what {
            Problem::Anchor => '&',
            Problem::Tag(_) => '!',
            _ => return found,
        };
        let Some(line) = text.lines().nth(marker.line().saturating_sub(1)) else {
            return found;
        };
        let before: Vec<char> = line.chars().take(marker.col()).collect();
        // The properties are the whitespace-separated words right before the node.
        let mut end = before.len();
        while end > 0 {
            while end > 0 && before[end - 1].is_whitespace() {
                end -= 1;
            }
            let mut start = end;
            while start > 0 && !before[start - 1].is_whitespace() {
                start -= 1;
            }
            match before.get(start) {
                Some(&c) if c == sigil => {
                    found.col = start + 1;
                    if let Problem::Tag(tag) = &mut found.what {
                        *tag = before[start..end].iter().collect(); // as written
                    }
                    return found;
                }
                Some('&' | '!') => end = start,
                _ => return found,
            }
        }
        found
    }
}

/// The task level carried by a mapping (`mapping`) or sequence opened now
/// under the innermost frame: the value of the top-level `root` is task
/// level 1; the value of a task's `subtasks` is a sequence of tasks one
/// level below it; an item of such a sequence is a task of that level.
fn child_task_level(stack: &[Frame], mapping: bool) -> Option<usize> {
    match stack {
        [Frame::Mapping { key: Some(key), .. }] if mapping && key == "root" => Some(1),
        [.., Frame::Sequence { item_level }] if mapping => *item_level,
        [
            ..,
            Frame::Mapping {
                task_level: Some(level),
                key: Some(key),
            },
        ] if !mapping && key == "subtasks" => Some(level + 1),
        _ => None,
    }
}

/// The innermost mapping's pending key has got its value.
fn take_value(stack: &mut [Frame]) {
    if let Some(Frame::Mapping { key, .. }) = stack.last_mut() {
        *key = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A chain of `levels` tasks in flow style (one line).
    fn flow_chain(levels: usize, name_last: bool) -> String {
        let mut tree = if name_last {
            format!("{{task: t{levels}, role: r}}")
        } else {
            "{role: r}".to_string()
        };
        for i in (1..levels).rev() {
            tree = format!("{{task: t{i}, subtasks: [{tree}]}}");
        }
        format!("root: {tree}\n")
    }

    #[test]
    fn trees_up_to_the_limit_pass() {
        assert_eq!(scan(&flow_chain(MAX_TASK_DEPTH, true)), None);
        assert_eq!(scan("places: { a: { x: 1, y: 2 } }\n"), None);
    }

    #[test]
    fn the_first_task_beyond_the_limit_is_named() {
        let text = flow_chain(MAX_TASK_DEPTH + 1, true);
        let found = scan(&text).expect("too deep");
        let name = format!("t{}", MAX_TASK_DEPTH + 1);
        assert_eq!(found.what, Problem::Tasks { task: name.clone() });
        assert_eq!(found.line, 1);
        assert_eq!(text.find(&name).map(|i| i + 1), Some(found.col));
    }

    #[test]
    fn a_task_without_a_name_is_located_at_its_mapping() {
        let text = flow_chain(MAX_TASK_DEPTH + 1, false);
        let found = scan(&text).expect("too deep");
        assert_eq!(
            found.what,
            Problem::Tasks {
                task: String::new()
            }
        );
        assert_eq!(text.find("{role").map(|i| i + 1), Some(found.col));
    }

    #[test]
    fn only_root_and_subtasks_make_task_levels() {
        // Deep nesting under another key is YAML depth, not task depth.
        let text = format!("other: {}1{}\n", "[".repeat(200), "]".repeat(200));
        assert_eq!(scan(&text), None);
        let text = format!("other:\n  {}x\n", "- ".repeat(MAX_YAML_DEPTH));
        assert_eq!(scan(&text).map(|d| d.what), Some(Problem::Yaml));
    }

    #[test]
    fn a_second_document_is_found_where_it_begins() {
        for text in [
            "a: 1\n---\nb: 2\n",
            "a: 1\n---\n",
            "---\na: 1\n...\n---\nb: 2\n",
        ] {
            let found = scan(text).expect("two documents");
            assert_eq!(found.what, Problem::SecondDocument, "{text:?}");
            let line = text.lines().position(|l| l == "---").map(|i| i + 1);
            let line = if text.starts_with("---") {
                Some(4)
            } else {
                line
            };
            assert_eq!((Some(found.line), found.col), (line, 1), "{text:?}");
        }
        assert_eq!(
            scan("---\na: 1\n...\n"),
            None,
            "one document, markers and all"
        );
    }

    #[test]
    fn anchors_aliases_and_tags_are_found() {
        let found = scan("a: &x [1]\nb: *x\n").expect("an anchor");
        assert_eq!((found.what, found.line, found.col), (Problem::Anchor, 1, 4));
        let found = scan("a: !!str 1\n").expect("a tag");
        assert_eq!(found.what, Problem::Tag("!!str".into()));
        let laughs = "a: &a [x, x]\nb: &b [*a, *a]\nc: [*b, *b]\n";
        assert_eq!(scan(laughs).map(|f| f.line), Some(1));
    }

    #[test]
    fn a_syntax_error_is_left_to_the_loader() {
        assert_eq!(scan("root: { task: t1, subtasks: [\n"), None);
    }
}
