//! Reading `experiment.yaml` node by node (marked-yaml's located nodes):
//! every value knows its `line:col`, unknown fields are problems naming
//! the fields allowed there, and reading goes on after a problem, so one
//! pass reports everything wrong with the file.

use marked_yaml::types::{MarkedMappingNode, MarkedScalarNode, MarkedSequenceNode};
use marked_yaml::{Node, Span};

/// The deepest nesting of mappings and sequences the file may have (the
/// format itself needs about ten levels).
pub(crate) const MAX_DEPTH: usize = 64;

/// One problem of the file, at `line:col` (0: the whole file).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    /// 1-based line (0: no line).
    pub line: usize,
    /// 1-based column.
    pub col: usize,
    /// What is wrong and what to write instead.
    pub message: String,
}

/// A string read from the file, with where it was.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Located {
    pub text: String,
    pub at: At,
}

/// A position in the file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct At {
    pub line: usize,
    pub col: usize,
}

impl At {
    pub(crate) fn of(span: &Span) -> Self {
        span.start().map_or(Self::default(), |m| Self {
            line: m.line(),
            col: m.column(),
        })
    }
}

/// Collects the problems of one file while it is read.
#[derive(Debug, Default)]
pub(crate) struct Reader {
    pub problems: Vec<Problem>,
}

/// Whether a plain scalar stands for nothing (`~`, `null` or empty).
pub(crate) fn is_null(scalar: &MarkedScalarNode) -> bool {
    scalar.may_coerce() && matches!(scalar.as_str(), "~" | "null" | "")
}

impl Reader {
    /// Records a problem at `at`.
    pub(crate) fn problem(&mut self, at: At, message: impl Into<String>) {
        self.problems.push(Problem {
            line: at.line,
            col: at.col,
            message: message.into(),
        });
    }

    /// `node` as a mapping whose keys are all in `allowed` (`what` names it
    /// in messages); an unknown key is a problem listing the allowed ones.
    pub(crate) fn mapping<'n>(
        &mut self,
        node: &'n Node,
        what: &str,
        allowed: &[&str],
    ) -> Option<&'n MarkedMappingNode> {
        let Some(map) = node.as_mapping() else {
            self.problem(
                At::of(node.span()),
                format!("{what} must be a mapping ({})", allowed.join(", ")),
            );
            return None;
        };
        for key in map.keys() {
            if !allowed.contains(&key.as_str()) {
                self.problem(
                    At::of(key.span()),
                    format!(
                        "unknown field `{}` in {what}; the fields are: {}",
                        key.as_str(),
                        allowed.join(", ")
                    ),
                );
            }
        }
        Some(map)
    }

    /// `node` as any mapping (its keys are names the caller checks).
    pub(crate) fn any_mapping<'n>(
        &mut self,
        node: &'n Node,
        what: &str,
    ) -> Option<&'n MarkedMappingNode> {
        let map = node.as_mapping();
        if map.is_none() {
            self.problem(At::of(node.span()), format!("{what} must be a mapping"));
        }
        map
    }

    /// `node` as a sequence.
    pub(crate) fn sequence<'n>(
        &mut self,
        node: &'n Node,
        what: &str,
    ) -> Option<&'n MarkedSequenceNode> {
        let seq = node.as_sequence();
        if seq.is_none() {
            self.problem(At::of(node.span()), format!("{what} must be a list"));
        }
        seq
    }

    /// `node` as a string.
    pub(crate) fn string(&mut self, node: &Node, what: &str) -> Option<Located> {
        match node.as_scalar() {
            Some(s) => Some(Located {
                text: s.as_str().to_string(),
                at: At::of(s.span()),
            }),
            None => {
                self.problem(
                    At::of(node.span()),
                    format!("{what} must be a name or text"),
                );
                None
            }
        }
    }

    /// `node` as a non-empty string without spaces.
    pub(crate) fn name(&mut self, node: &Node, what: &str) -> Option<Located> {
        let name = self.string(node, what)?;
        if name.text.is_empty() || name.text.chars().any(char::is_whitespace) {
            self.problem(
                name.at,
                format!("{what} must be a name without spaces, not `{}`", name.text),
            );
            return None;
        }
        Some(name)
    }

    /// `node` as one name or a list of names (at least one).
    pub(crate) fn names(&mut self, node: &Node, what: &str) -> Option<Vec<Located>> {
        match node {
            Node::Sequence(items) => {
                let names: Vec<Located> = items.iter().filter_map(|n| self.name(n, what)).collect();
                if items.is_empty() {
                    self.problem(At::of(node.span()), format!("{what}: name at least one"));
                    return None;
                }
                (names.len() == items.len()).then_some(names)
            }
            _ => self.name(node, what).map(|n| vec![n]),
        }
    }

    /// `node` as one string or a list of strings (at least one).
    pub(crate) fn strings(&mut self, node: &Node, what: &str) -> Option<Vec<Located>> {
        match node {
            Node::Sequence(items) => {
                let values: Vec<Located> =
                    items.iter().filter_map(|n| self.string(n, what)).collect();
                if items.is_empty() {
                    self.problem(At::of(node.span()), format!("{what}: give at least one"));
                    return None;
                }
                (values.len() == items.len()).then_some(values)
            }
            _ => self.string(node, what).map(|n| vec![n]),
        }
    }

    /// `node` as a finite number.
    pub(crate) fn number(&mut self, node: &Node, what: &str) -> Option<f64> {
        let value = node
            .as_scalar()
            .and_then(|s| s.as_f64())
            .filter(|v| v.is_finite());
        if value.is_none() {
            self.problem(At::of(node.span()), format!("{what} must be a number"));
        }
        value
    }

    /// `node` as a boolean.
    pub(crate) fn boolean(&mut self, node: &Node, what: &str) -> Option<bool> {
        let value = node.as_scalar().and_then(MarkedScalarNode::as_bool);
        if value.is_none() {
            self.problem(
                At::of(node.span()),
                format!("{what} must be `true` or `false`"),
            );
        }
        value
    }

    /// `node` as a whole number ≥ 0 (a weight).
    pub(crate) fn weight(&mut self, node: &Node, what: &str) -> Option<u32> {
        let value = node.as_scalar().and_then(|s| s.as_u32());
        if value.is_none() {
            self.problem(
                At::of(node.span()),
                format!("{what} must be a whole number of 0 or more (a weight)"),
            );
        }
        value
    }

    /// `node` as `[a, b]` with a ≤ b.
    pub(crate) fn range(&mut self, node: &Node, what: &str) -> Option<(f64, f64)> {
        let pair = self.pair(node, what)?;
        if pair.0 > pair.1 {
            self.problem(
                At::of(node.span()),
                format!(
                    "{what}: [{}, {}] goes down; write [low, high]",
                    pair.0, pair.1
                ),
            );
            return None;
        }
        Some(pair)
    }

    /// `node` as `[x, y]`.
    pub(crate) fn pair(&mut self, node: &Node, what: &str) -> Option<(f64, f64)> {
        let items = node.as_sequence().filter(|s| s.len() == 2);
        let Some(items) = items else {
            self.problem(
                At::of(node.span()),
                format!("{what} must be two numbers, `[a, b]`"),
            );
            return None;
        };
        let a = self.number(&items[0], what)?;
        let b = self.number(&items[1], what)?;
        Some((a, b))
    }
}

/// The deepest nesting of `text`, with where it first goes beyond
/// [`MAX_DEPTH`] (read from the parser's events, without recursion, before
/// the recursive loader runs). A syntax error ends the scan: the loader
/// reports it.
pub(crate) fn too_deep(text: &str) -> Option<At> {
    use yaml_rust2::parser::{Event, Parser};
    let mut parser = Parser::new_from_str(text);
    let mut depth = 0usize;
    loop {
        let Ok((event, at)) = parser.next_token() else {
            return None;
        };
        match event {
            Event::MappingStart(..) | Event::SequenceStart(..) => {
                depth += 1;
                if depth > MAX_DEPTH {
                    return Some(At {
                        line: at.line(),
                        col: at.col() + 1,
                    });
                }
            }
            Event::MappingEnd | Event::SequenceEnd => depth = depth.saturating_sub(1),
            Event::StreamEnd => return None,
            _ => {}
        }
    }
}

/// The file's root node, or the problem that stops it from loading.
pub(crate) fn load(text: &str) -> Result<Node, Problem> {
    if let Some(at) = too_deep(text) {
        return Err(Problem {
            line: at.line,
            col: at.col,
            message: format!("nested more than {MAX_DEPTH} levels deep"),
        });
    }
    let options = marked_yaml::LoaderOptions::default().error_on_duplicate_keys(true);
    marked_yaml::parse_yaml_with_options(0, text, options).map_err(|err| {
        use marked_yaml::LoadError as E;
        let marker = match &err {
            E::TopLevelMustBeMapping(m)
            | E::TopLevelMustBeSequence(m)
            | E::UnexpectedAnchor(m)
            | E::MappingKeyMustBeScalar(m)
            | E::UnexpectedTag(m)
            | E::ScanError(m, _) => Some(*m),
            E::DuplicateKey(inner) => inner.key.span().start().copied(),
        };
        let text = err.to_string();
        let message = match &marker {
            Some(m) => text
                .strip_prefix(&format!("{m}: "))
                .unwrap_or(&text)
                .to_string(),
            None => text,
        };
        Problem {
            line: marker.map_or(0, |m| m.line()),
            col: marker.map_or(0, |m| m.column()),
            message,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_fields_and_bad_values_are_all_reported_where_they_are() {
        let node = load("a: 1\nb: x\ncolour: red\n").expect("yaml");
        let mut r = Reader::default();
        let map = r.mapping(&node, "the file", &["a", "b"]).expect("mapping");
        assert!(r.number(&map["b"], "`b`").is_none());
        assert_eq!(r.number(&map["a"], "`a`"), Some(1.0));
        assert_eq!(
            r.problems,
            [
                Problem {
                    line: 3,
                    col: 1,
                    message: "unknown field `colour` in the file; the fields are: a, b".into()
                },
                Problem {
                    line: 2,
                    col: 4,
                    message: "`b` must be a number".into()
                }
            ]
        );
    }

    #[test]
    fn deep_nesting_and_syntax_errors_are_located() {
        let deep = "a: ".to_string() + &"[".repeat(100) + &"]".repeat(100) + "\n";
        let err = load(&deep).expect_err("too deep");
        // The root mapping is level 1, so the 64th `[` (column 3 + 64) is
        // the first level beyond MAX_DEPTH.
        assert_eq!((err.line, err.col), (1, 3 + MAX_DEPTH));
        let err = load("a: [1, 2\n").expect_err("syntax");
        assert!(err.line >= 1, "{err:?}");
        let err = load("a: 1\na: 2\n").expect_err("duplicate");
        assert_eq!(err.line, 2, "{err:?}");
    }
}
