//! Benchmark figures and how they are printed: an aligned table for people,
//! or one JSON object per line for scripts.

use std::io::Write;

use serde::Serialize;

/// One measured figure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Figure {
    /// Stable name scripts rely on, e.g. `trigger_call_us`.
    pub name: String,
    /// The measured value.
    pub value: f64,
    /// Unit of `value` (`ms`, `us`, `ns`, `hz`, `pct`, `ratio`, `x`, ...).
    pub unit: String,
    /// The baseline measured side by side in the same run, if any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub baseline: Option<f64>,
    /// `value / baseline`, if a baseline was measured.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ratio: Option<f64>,
}

impl Figure {
    /// A figure without a baseline.
    pub fn new(name: impl Into<String>, value: f64, unit: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            value,
            unit: unit.into(),
            baseline: None,
            ratio: None,
        }
    }

    /// A figure with a baseline measured in the same run; the ratio is `value / baseline`.
    pub fn with_baseline(
        name: impl Into<String>,
        value: f64,
        unit: impl Into<String>,
        baseline: f64,
    ) -> Self {
        let ratio = if baseline != 0.0 {
            Some(value / baseline)
        } else {
            None
        };
        Self {
            baseline: Some(baseline),
            ratio,
            ..Self::new(name, value, unit)
        }
    }
}

/// Prints the figures to stdout as a table or as JSON lines.
pub fn print(figures: &[Figure], json: bool) -> anyhow::Result<()> {
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    if json {
        for figure in figures {
            writeln!(out, "{}", serde_json::to_string(figure)?)?;
        }
        return Ok(());
    }
    write!(out, "{}", table(figures))?;
    Ok(())
}

/// Renders the figures as an aligned text table.
pub fn table(figures: &[Figure]) -> String {
    let width = figures
        .iter()
        .map(|f| f.name.len())
        .max()
        .unwrap_or(4)
        .max(4);
    let mut text = format!(
        "{:<width$}  {:>14}  {:<6}  {:>14}  {:>9}\n",
        "name", "value", "unit", "baseline", "ratio"
    );
    for f in figures {
        let baseline = f.baseline.map(format_value).unwrap_or_default();
        let ratio = f.ratio.map(|r| format!("{r:.2}")).unwrap_or_default();
        text.push_str(&format!(
            "{:<width$}  {:>14}  {:<6}  {:>14}  {:>9}\n",
            f.name,
            format_value(f.value),
            f.unit,
            baseline,
            ratio
        ));
    }
    text
}

fn format_value(v: f64) -> String {
    if v.abs() >= 100.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.3}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratio_is_value_over_baseline() {
        let f = Figure::with_baseline("x", 10.0, "us", 4.0);
        assert_eq!(f.ratio, Some(2.5));
    }

    #[test]
    fn json_lines_omit_missing_baseline() {
        let f = Figure::new("compile_cold_ms", 1.5, "ms");
        let line = serde_json::to_string(&f).expect("serializes");
        assert_eq!(
            line,
            r#"{"name":"compile_cold_ms","value":1.5,"unit":"ms"}"#
        );
    }

    #[test]
    fn table_lists_every_figure() {
        let t = table(&[
            Figure::new("a_ms", 1.0, "ms"),
            Figure::new("b_us", 2.0, "us"),
        ]);
        assert_eq!(t.lines().count(), 3);
        assert!(t.contains("a_ms") && t.contains("b_us"));
    }
}
