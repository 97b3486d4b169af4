//! Nesting limits, checked on the raw YAML text before anything recursive
//! runs.
//!
//! Everything after this check recurses once per level of nesting: the YAML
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

/// A file nested beyond a limit: where, and what.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct TooDeep {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub col: usize,
    /// What is too deep.
    pub what: Depth,
}

/// Which limit a file exceeds.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Depth {
    /// A task at level `MAX_TASK_DEPTH + 1`, named `task` (empty if it has no
    /// `task:` field).
    Tasks {
        /// The first task beyond the limit.
        task: String,
    },
    /// A mapping or sequence at level `MAX_YAML_DEPTH + 1`.
    Yaml,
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

/// Scans `text` and returns the first place nested beyond [`MAX_TASK_DEPTH`]
/// levels of tasks or [`MAX_YAML_DEPTH`] levels of YAML, in document order.
/// A task's level follows `root:` and `subtasks:` from the top-level mapping.
/// A YAML syntax error ends the scan quietly: the loader reports it.
pub(crate) fn check(text: &str) -> Option<TooDeep> {
    let mut parser = Parser::new_from_str(text);
    let mut stack: Vec<Frame> = Vec::new();
    let mut pending: Option<Pending> = None;
    let unnamed = |p: Pending| {
        TooDeep::at(
            p.at,
            Depth::Tasks {
                task: String::new(),
            },
        )
    };
    loop {
        let Ok((event, at)) = parser.next_token() else {
            return pending.map(unnamed);
        };
        match event {
            Event::StreamEnd | Event::DocumentEnd => return pending.map(unnamed),
            Event::MappingStart(..) | Event::SequenceStart(..) => {
                if stack.len() >= MAX_YAML_DEPTH {
                    return Some(pending.map_or_else(|| TooDeep::at(at, Depth::Yaml), unnamed));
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
                        return Some(TooDeep::at(at, Depth::Tasks { task: value }));
                    }
                    Some(Frame::Mapping {
                        key: key @ None, ..
                    }) => *key = Some(value),
                    _ => take_value(&mut stack),
                }
            }
            Event::Alias(_) => take_value(&mut stack),
            Event::Nothing | Event::StreamStart | Event::DocumentStart => {}
        }
    }
}

impl TooDeep {
    fn at(marker: Marker, what: Depth) -> Self {
        TooDeep {
            line: marker.line(),
            col: marker.col() + 1,
            what,
        }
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
        assert_eq!(check(&flow_chain(MAX_TASK_DEPTH, true)), None);
        assert_eq!(check("places: { a: { x: 1, y: 2 } }\n"), None);
    }

    #[test]
    fn the_first_task_beyond_the_limit_is_named() {
        let text = flow_chain(MAX_TASK_DEPTH + 1, true);
        let found = check(&text).expect("too deep");
        let name = format!("t{}", MAX_TASK_DEPTH + 1);
        assert_eq!(found.what, Depth::Tasks { task: name.clone() });
        assert_eq!(found.line, 1);
        assert_eq!(text.find(&name).map(|i| i + 1), Some(found.col));
    }

    #[test]
    fn a_task_without_a_name_is_located_at_its_mapping() {
        let text = flow_chain(MAX_TASK_DEPTH + 1, false);
        let found = check(&text).expect("too deep");
        assert_eq!(
            found.what,
            Depth::Tasks {
                task: String::new()
            }
        );
        assert_eq!(text.find("{role").map(|i| i + 1), Some(found.col));
    }

    #[test]
    fn only_root_and_subtasks_make_task_levels() {
        // Deep nesting under another key is YAML depth, not task depth.
        let text = format!("other: {}1{}\n", "[".repeat(200), "]".repeat(200));
        assert_eq!(check(&text), None);
        let text = format!("other:\n  {}x\n", "- ".repeat(MAX_YAML_DEPTH));
        assert_eq!(check(&text).map(|d| d.what), Some(Depth::Yaml));
    }

    #[test]
    fn a_syntax_error_is_left_to_the_loader() {
        assert_eq!(check("root: { task: t1, subtasks: [\n"), None);
    }
}
