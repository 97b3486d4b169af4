//! Where in a YAML document a deserialization error belongs.
//!
//! marked-yaml gives some errors no span (an unknown field or variant), or a
//! coarse one (the enclosing value). For an error that names the offending
//! field or variant, the name is searched beneath the node the error's serde
//! path leads to (the whole document when there is no path), so the error
//! points at the name itself, whatever features marked-yaml was built with.
//! An error with neither a span nor a name (a custom error of a field's
//! check, such as a number that is not finite) is located at the value the
//! serde path leads to.

use marked_yaml::{FromNodeError, Marker, Node};

/// The best position for a deserialization error of `text`.
pub(crate) fn error_marker(text: &str, err: &FromNodeError) -> Option<Marker> {
    let given = err.start_mark().filter(|m| m.line() > 0);
    let name = match &**err {
        marked_yaml::Error::UnknownFieldError(field, _, _) => Some(field.clone()),
        marked_yaml::Error::Other(message, _) if message.starts_with("unknown variant") => {
            backticked(message)
        }
        _ => None,
    };
    let path = err.path().unwrap_or("");
    match name {
        Some(name) => search(text, path, &name).or(given),
        None => given
            .or_else(|| {
                let name = backticked(&(**err).to_string())?;
                search(text, path, &name)
            })
            .or_else(|| at_path(text, path)),
    }
}

/// Where the node a non-empty serde path leads to starts.
fn at_path(text: &str, path: &str) -> Option<Marker> {
    if path.is_empty() {
        return None;
    }
    let root = marked_yaml::parse_yaml(0, text).ok()?;
    node_at(&root, path).span().start().copied()
}

/// The scalar written at `marker`, if one starts there.
pub(crate) fn scalar_at(text: &str, marker: Marker) -> Option<String> {
    let root = marked_yaml::parse_yaml(0, text).ok()?;
    find_scalar(&root, marker)
}

fn find_scalar(node: &Node, marker: Marker) -> Option<String> {
    let same = |m: Option<&Marker>| {
        m.is_some_and(|m| m.line() == marker.line() && m.column() == marker.column())
    };
    match node {
        Node::Scalar(s) => same(s.span().start()).then(|| s.as_str().to_string()),
        Node::Sequence(items) => items.iter().find_map(|n| find_scalar(n, marker)),
        Node::Mapping(map) => map.iter().find_map(|(k, v)| {
            if same(k.span().start()) {
                Some(k.as_str().to_string())
            } else {
                find_scalar(v, marker)
            }
        }),
    }
}

fn search(text: &str, path: &str, name: &str) -> Option<Marker> {
    let root = marked_yaml::parse_yaml(0, text).ok()?;
    find_name(node_at(&root, path), name).or_else(|| find_name(&root, name))
}

/// The node a rendered serde path (`skills.navigate.cost`, `robots[2].pose`)
/// leads to, as far as it can be followed.
fn node_at<'a>(root: &'a Node, path: &str) -> &'a Node {
    let mut node = root;
    for part in path.split('.').filter(|p| !p.is_empty()) {
        let (key, indexes) = part.split_at(part.find('[').unwrap_or(part.len()));
        if !key.is_empty() {
            match node.as_mapping().and_then(|m| m.get(key)) {
                Some(next) => node = next,
                None => return node,
            }
        }
        for index in indexes
            .split(['[', ']'])
            .filter_map(|i| i.parse::<usize>().ok())
        {
            match node.as_sequence().and_then(|s| s.get(index)) {
                Some(next) => node = next,
                None => return node,
            }
        }
    }
    node
}

/// The first `quoted` name of a message.
fn backticked(message: &str) -> Option<String> {
    let start = message.find('`')? + 1;
    let len = message[start..].find('`')?;
    Some(message[start..start + len].to_string())
}

/// The first mapping key or scalar equal to `name`, in document order.
fn find_name(node: &Node, name: &str) -> Option<Marker> {
    match node {
        Node::Scalar(s) => (s.as_str() == name)
            .then(|| s.span().start().copied())
            .flatten(),
        Node::Sequence(items) => items.iter().find_map(|n| find_name(n, name)),
        Node::Mapping(map) => map.iter().find_map(|(k, v)| {
            if k.as_str() == name {
                k.span().start().copied()
            } else {
                find_name(v, name)
            }
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOC: &str = "skills:\n  a:\n    cost: navigation\n  b:\n    cost: { fixed_s: 3 }\n";

    #[test]
    fn a_path_narrows_the_search() {
        let root = marked_yaml::parse_yaml(0, DOC).expect("yaml");
        let node = node_at(&root, "skills.b.cost");
        let marker = find_name(node, "fixed_s").expect("found");
        assert_eq!((marker.line(), marker.column()), (5, 13));
    }

    #[test]
    fn an_unfollowable_path_stops_where_it_can() {
        let root = marked_yaml::parse_yaml(0, DOC).expect("yaml");
        let node = node_at(&root, "skills.zzz[3].cost");
        assert!(node.as_mapping().is_some_and(|m| m.get("a").is_some()));
    }
}
