//! The paper's Figure 7 as SVG: Table 1's counts as grouped bars, adaptask
//! beside the paper's 40 Gazebo runs (hand-written SVG, no dependency).

use std::fmt::Write as _;

use crate::experiment::{Counts, ExperimentTable, PAPER};

const WIDTH: f64 = 720.0;
const HEIGHT: f64 = 360.0;
const LEFT: f64 = 50.0;
const BOTTOM: f64 = 300.0;
const TOP: f64 = 40.0;

fn rows(c: &Counts) -> [(&'static str, usize); 6] {
    [
        ("completed", c.completed),
        ("failures before", c.failures_before),
        ("failures after", c.failures_after),
        ("correct selections", c.adaptation_successes),
        ("wrong selections", c.adaptation_failures),
        ("total", c.total),
    ]
}

impl ExperimentTable {
    /// Table 1 as a grouped bar chart (SVG): adaptask's counts, as a
    /// percentage of its cases, beside the paper's.
    pub fn svg_chart(&self) -> String {
        let ours = self.counts();
        let mut out = String::new();
        let _ = writeln!(
            out,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" font-family="sans-serif" font-size="11">"#
        );
        let _ = writeln!(
            out,
            r#"<text x="{}" y="20" text-anchor="middle" font-size="14">Table 1: adaptask ({} cases) beside the paper (40 runs in Gazebo), % of cases</text>"#,
            WIDTH / 2.0,
            ours.total
        );
        let scale = (BOTTOM - TOP) / 100.0;
        for pct in [0, 25, 50, 75, 100] {
            let y = BOTTOM - f64::from(pct) * scale;
            let _ = writeln!(
                out,
                r##"<line x1="{LEFT}" y1="{y}" x2="{}" y2="{y}" stroke="#ddd"/><text x="{}" y="{}" text-anchor="end">{pct}</text>"##,
                WIDTH - 10.0,
                LEFT - 4.0,
                y + 4.0
            );
        }
        let groups = rows(&ours).len() as f64;
        let slot = (WIDTH - LEFT - 10.0) / groups;
        let bar = slot * 0.35;
        let pct = |n: usize, total: usize| 100.0 * n as f64 / total.max(1) as f64;
        for (i, ((name, n), (_, p))) in rows(&ours).into_iter().zip(rows(&PAPER)).enumerate() {
            let x = LEFT + slot * i as f64 + slot * 0.15;
            for (j, (count, total, colour)) in
                [(n, ours.total, "#1f77b4"), (p, PAPER.total, "#bbbbbb")]
                    .into_iter()
                    .enumerate()
            {
                let h = pct(count, total) * scale;
                let bx = x + bar * j as f64;
                let _ = writeln!(
                    out,
                    r#"<rect x="{bx:.1}" y="{:.1}" width="{bar:.1}" height="{h:.1}" fill="{colour}"/><text x="{:.1}" y="{:.1}" text-anchor="middle">{count}</text>"#,
                    BOTTOM - h,
                    bx + bar / 2.0,
                    BOTTOM - h - 3.0
                );
            }
            let _ = writeln!(
                out,
                r#"<text x="{:.1}" y="{}" text-anchor="middle" font-size="10">{name}</text>"#,
                x + bar,
                BOTTOM + 16.0
            );
        }
        let _ = writeln!(
            out,
            r##"<rect x="{LEFT}" y="{}" width="10" height="10" fill="#1f77b4"/><text x="{}" y="{}">adaptask</text><rect x="{}" y="{}" width="10" height="10" fill="#bbbbbb"/><text x="{}" y="{}">paper</text>"##,
            BOTTOM + 32.0,
            LEFT + 14.0,
            BOTTOM + 41.0,
            LEFT + 90.0,
            BOTTOM + 32.0,
            LEFT + 104.0,
            BOTTOM + 41.0
        );
        out.push_str("</svg>\n");
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn an_empty_table_draws_the_paper_bars() {
        let table = ExperimentTable {
            cases: Vec::new(),
            alternatives: Vec::new(),
            wall: Duration::ZERO,
            workers: 1,
        };
        let svg = table.svg_chart();
        assert!(svg.starts_with("<svg"));
        assert!(svg.trim_end().ends_with("</svg>"));
        assert!(svg.contains(">33</text>"), "the paper's completed count");
        assert_eq!(svg.matches("<rect").count(), 12 + 2);
    }
}
