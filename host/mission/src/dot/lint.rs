//! Structural checks of DOT text, enough to catch a broken drawing without
//! Graphviz: balanced braces and brackets outside strings, closed strings,
//! and every edge endpoint declared as a node statement.

use std::collections::BTreeSet;

/// What is wrong with a DOT text.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum LintError {
    /// A `}` or `]` without its opening partner, or one left open at the end.
    #[error("line {line}: unbalanced `{bracket}`")]
    Unbalanced {
        /// 1-based line.
        line: usize,
        /// The bracket.
        bracket: char,
    },
    /// A string still open at the end of a line (DOT strings here never span lines).
    #[error("line {line}: unterminated string")]
    OpenString {
        /// 1-based line.
        line: usize,
    },
    /// An edge names a node that no node statement declares.
    #[error("line {line}: edge endpoint {node} is not declared as a node")]
    UndeclaredNode {
        /// 1-based line.
        line: usize,
        /// The endpoint.
        node: String,
    },
    /// The text does not start with `digraph`.
    #[error("the text does not start with `digraph`")]
    NotDigraph,
}

/// Checks the structure of `text` (as written by this module: one statement per line).
///
/// # Errors
///
/// The first problem found.
pub fn check(text: &str) -> Result<(), LintError> {
    if !text.trim_start().starts_with("digraph") {
        return Err(LintError::NotDigraph);
    }
    let mut stack: Vec<char> = Vec::new();
    let mut declared = BTreeSet::new();
    let mut edges = Vec::new();
    for (index, line) in text.lines().enumerate() {
        let number = index + 1;
        let tokens = tokens(line, number, &mut stack)?;
        match tokens.as_slice() {
            [Token::Str(from), Token::Arrow, Token::Str(to), ..] => {
                edges.push((number, from.clone()));
                edges.push((number, to.clone()));
            }
            [Token::Str(node), Token::Open('['), ..] => {
                declared.insert(node.clone());
            }
            _ => {}
        }
    }
    if let Some(open) = stack.pop() {
        return Err(LintError::Unbalanced {
            line: text.lines().count(),
            bracket: open,
        });
    }
    for (line, node) in edges {
        if !declared.contains(&node) {
            return Err(LintError::UndeclaredNode { line, node });
        }
    }
    Ok(())
}

#[derive(Debug, PartialEq)]
enum Token {
    Str(String),
    Arrow,
    Open(char),
    Other,
}

fn tokens(line: &str, number: usize, stack: &mut Vec<char>) -> Result<Vec<Token>, LintError> {
    let mut out = Vec::new();
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' => {
                let mut text = String::new();
                let mut closed = false;
                while let Some(c) = chars.next() {
                    match c {
                        '\\' => {
                            if let Some(escaped) = chars.next() {
                                text.push('\\');
                                text.push(escaped);
                            }
                        }
                        '"' => {
                            closed = true;
                            break;
                        }
                        c => text.push(c),
                    }
                }
                if !closed {
                    return Err(LintError::OpenString { line: number });
                }
                out.push(Token::Str(text));
            }
            '{' | '[' => {
                stack.push(c);
                out.push(Token::Open(c));
            }
            '}' | ']' => {
                let opening = if c == '}' { '{' } else { '[' };
                if stack.pop() != Some(opening) {
                    return Err(LintError::Unbalanced {
                        line: number,
                        bracket: c,
                    });
                }
                out.push(Token::Other);
            }
            '-' if chars.peek() == Some(&'>') => {
                chars.next();
                out.push(Token::Arrow);
            }
            c if c.is_whitespace() => {}
            _ => out.push(Token::Other),
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepts_declared_edges() {
        let text = "digraph \"g\" {\n  \"a\" [label=\"x \\\"y\\\"\"];\n  \"b\" [shape=box];\n  \"a\" -> \"b\" [label=\"1\"];\n}\n";
        assert_eq!(check(text), Ok(()));
    }

    #[test]
    fn finds_undeclared_endpoint() {
        let text = "digraph \"g\" {\n  \"a\" [shape=box];\n  \"a\" -> \"c\";\n}\n";
        assert_eq!(
            check(text),
            Err(LintError::UndeclaredNode {
                line: 3,
                node: "c".into()
            })
        );
    }

    #[test]
    fn finds_unbalanced_braces_and_open_strings() {
        assert!(matches!(
            check("digraph g {\n"),
            Err(LintError::Unbalanced { .. })
        ));
        assert!(matches!(
            check("digraph g {\n}\n}\n"),
            Err(LintError::Unbalanced { line: 3, .. })
        ));
        assert_eq!(
            check("digraph g {\n \"a [shape=box];\n}\n"),
            Err(LintError::OpenString { line: 2 })
        );
        assert_eq!(check("graph g {}"), Err(LintError::NotDigraph));
    }
}
