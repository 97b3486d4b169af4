//! `adaptask graph --svg`: the drawing as SVG, laid out by layout-rs (pure
//! Rust, no Graphviz needed) from the same DOT text `adaptask graph`
//! prints.
//!
//! layout-rs draws nodes, edges and labels; it has no clusters (the DOT's
//! boxes around each alternative and each robot's plans) and no diamond or
//! parallelogram. So before layout each cluster's label moves onto the
//! edge that enters it (`lhead`), or else onto its first node (a robot's
//! plans start with `turtlebot1 (carrier)`), and methods are drawn as
//! boxes. The DOT output keeps all of it, for Graphviz.

use std::panic::{AssertUnwindSafe, catch_unwind};

use layout::backends::svg::SVGWriter;
use layout::gv::{DotParser, GraphBuilder};

/// The SVG drawing of `dot` (as `adaptask_mission::dot` writes it).
pub fn svg(dot: &str) -> anyhow::Result<String> {
    let dot = for_layout(dot);
    let mut parser = DotParser::new(&dot);
    let graph = parser
        .process()
        .map_err(|e| anyhow::anyhow!("the drawing's DOT cannot be laid out: {e}"))?;
    // layout-rs asserts on what it cannot place; a drawing that trips it
    // fails this command with the reason, not with a panic.
    catch_unwind(AssertUnwindSafe(|| {
        let mut builder = GraphBuilder::new();
        builder.visit_graph(&graph);
        let mut visual = builder.get();
        let mut writer = SVGWriter::new();
        visual.do_it(false, false, false, &mut writer);
        writer.finalize()
    }))
    .map_err(|panic| {
        let reason = panic
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default();
        anyhow::anyhow!("layout-rs could not lay the drawing out: {reason}")
    })
}

/// The DOT as layout-rs can draw it: each cluster's label on the edge
/// into it or on its first node, methods as boxes. `dot` has one statement
/// per line, as `adaptask_mission::dot` writes it.
fn for_layout(dot: &str) -> String {
    let lines: Vec<&str> = dot.lines().collect();
    // Cluster name → its label, and the line of its first node.
    let mut clusters: Vec<(String, String, Option<usize>)> = Vec::new();
    let mut open: Vec<usize> = Vec::new();
    for (at, line) in lines.iter().enumerate() {
        let line = line.trim();
        if let Some(rest) = line.strip_prefix("subgraph \"") {
            let name = rest.split('"').next().unwrap_or_default().to_string();
            clusters.push((name, String::new(), None));
            open.push(clusters.len() - 1);
        } else if line == "}" {
            open.pop();
        } else if let Some(&current) = open.last() {
            let cluster = &mut clusters[current];
            if let Some(label) = line.strip_prefix("label=\"") {
                cluster.1 = label.split('"').next().unwrap_or_default().to_string();
            } else if cluster.2.is_none() && is_node(line) {
                cluster.2 = Some(at);
            }
        }
    }
    let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    for (name, label, first) in clusters.iter().filter(|c| !c.1.is_empty()) {
        let entry = format!("lhead=\"{name}\"");
        let into = out.iter().position(|l| l.contains(&entry));
        if let Some(line) = into.or(*first) {
            out[line] = prepend_label(&out[line], label);
        }
    }
    out.join("\n")
        .replace("shape=diamond", "shape=box")
        .replace("shape=parallelogram", "shape=box")
}

/// Whether `line` declares a node (`"id" [...]`, not an edge).
fn is_node(line: &str) -> bool {
    line.starts_with('"') && !line.contains("->") && line.contains('[')
}

/// `line` with `text` and a line break before its `label="…"`, or with
/// `text` alone when it already says the label (`alternative fast` and
/// `fast`).
fn prepend_label(line: &str, text: &str) -> String {
    let key = "label=\"";
    let Some(at) = line.find(key) else {
        return line.to_string();
    };
    let (head, tail) = line.split_at(at + key.len());
    let old = tail.split('"').next().unwrap_or_default();
    if !old.is_empty() && text.contains(old) {
        return format!("{head}{text}{}", &tail[old.len()..]);
    }
    format!("{head}{text}\\n{tail}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_drawing_has_its_nodes_and_labels() {
        let svg = svg("digraph { a [shape=diamond, label=\"m_a\"]; a -> b [label=\"1\"]; }")
            .expect("laid out");
        assert!(svg.starts_with("<svg") || svg.contains("<svg"), "{svg}");
        assert!(svg.contains("m_a") && svg.contains(">1<"), "{svg}");
    }

    #[test]
    fn a_clusters_label_goes_onto_the_edge_into_it_or_its_first_node() {
        let dot = [
            "digraph {",
            "  subgraph \"cluster_r1\" {",
            "    label=\"r1 (carrier)\";",
            "    \"r1/0\" [label=\"task go\"];",
            "    subgraph \"cluster_alt\" {",
            "      label=\"alternative fast\"; style=dashed;",
            "      \"r1/alt/0\" [label=\"task run\"];",
            "    }",
            "  }",
            "  \"r1/0\" -> \"r1/alt/0\" [lhead=\"cluster_alt\", label=\"fast\"];",
            "}",
        ]
        .join("\n");
        let laid = for_layout(&dot);
        assert!(
            laid.contains("[label=\"r1 (carrier)\\ntask go\"]"),
            "{laid}"
        );
        assert!(laid.contains("label=\"alternative fast\"]"), "{laid}");
        assert!(laid.contains("[label=\"task run\"]"), "{laid}");
    }

    #[test]
    fn bad_dot_is_an_error_not_a_panic() {
        let err = svg("digraph { a -> ; }").expect_err("refused");
        assert!(err.to_string().contains("cannot be laid out"), "{err}");
    }
}
