//! Reading the flat MissionControl / MutRoSe iHTN JSON: `id → node`, root `"0"`.
//!
//! The form (as in MissionControl's `ihtn_*.json` files):
//!
//! ```json
//! { "0": { "name": "ROOT", "type": "task", "parent": "-1",
//!          "agents": ["r1", "nurse"], "children": ["1"] },
//!   "4": { "name": "navto", "type": "action", "parent": "3",
//!          "locations": ["Kitchen"], "agents": ["r1"], "children": "" } }
//! ```
//!
//! `children` and `locations` are either a list of strings or the empty
//! string `""` (MutRoSe writes `""` for "none"). Fields not listed here are
//! ignored, so newer MutRoSe output with extra fields still reads.

use std::collections::BTreeMap;
use std::fmt;

use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};

/// What a node of the flat iHTN is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum NodeType {
    /// An abstract task: its children are the one method chosen for it.
    Task,
    /// A method: its children are tasks and actions.
    Method,
    /// A primitive action: a leaf done by its agents.
    Action,
}

/// One node of the flat iHTN, as written in the JSON.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct RawNode {
    /// Task, method or action name (not unique: `navto` appears many times).
    pub name: String,
    /// The node's kind.
    #[serde(rename = "type")]
    pub node_type: NodeType,
    /// Id of the parent node, `"-1"` for the root.
    pub parent: String,
    /// The agents (robots and humans) involved.
    #[serde(default, deserialize_with = "list_or_empty")]
    pub agents: Vec<String>,
    /// Ids of the children, in listed order.
    #[serde(default, deserialize_with = "list_or_empty")]
    pub children: Vec<String>,
    /// Places the node refers to (for `navto`, the destination).
    #[serde(default, deserialize_with = "list_or_empty")]
    pub locations: Vec<String>,
}

/// Parses the JSON text into its nodes by id.
///
/// # Errors
///
/// The `serde_json` error, which names the line and column and what was
/// expected there (e.g. "missing field `type`", "unknown variant `goal`").
pub fn parse(text: &str) -> Result<BTreeMap<String, RawNode>, serde_json::Error> {
    serde_json::from_str(text)
}

/// Accepts a list of strings or a string: `""` is the empty list, any other
/// string a one-element list.
fn list_or_empty<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Vec<String>, D::Error> {
    struct ListOrEmpty;

    impl<'de> Visitor<'de> for ListOrEmpty {
        type Value = Vec<String>;

        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str("a list of strings or \"\"")
        }

        fn visit_str<E: de::Error>(self, value: &str) -> Result<Self::Value, E> {
            if value.is_empty() {
                Ok(Vec::new())
            } else {
                Ok(vec![value.to_owned()])
            }
        }

        fn visit_unit<E: de::Error>(self) -> Result<Self::Value, E> {
            Ok(Vec::new())
        }

        fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
            let mut items = Vec::new();
            while let Some(item) = seq.next_element::<String>()? {
                items.push(item);
            }
            Ok(items)
        }
    }

    deserializer.deserialize_any(ListOrEmpty)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn empty_string_means_no_children() {
        let nodes = parse(
            r#"{"0": {"name": "ROOT", "type": "action", "parent": "-1",
                      "agents": ["r1"], "children": "", "locations": ""}}"#,
        )
        .expect("valid");
        assert!(nodes["0"].children.is_empty());
        assert!(nodes["0"].locations.is_empty());
        assert_eq!(nodes["0"].agents, ["r1"]);
    }

    #[test]
    fn missing_field_names_line_and_field() {
        let err =
            parse("{\n  \"0\": {\"name\": \"ROOT\", \"parent\": \"-1\"}\n}").expect_err("no type");
        let text = err.to_string();
        assert!(text.contains("missing field `type`"), "{text}");
        assert_eq!(err.line(), 2, "{text}");
    }

    #[test]
    fn unknown_node_type_is_named() {
        let err =
            parse(r#"{"0": {"name": "G", "type": "goal", "parent": "-1"}}"#).expect_err("bad type");
        assert!(err.to_string().contains("unknown variant `goal`"), "{err}");
    }
}
