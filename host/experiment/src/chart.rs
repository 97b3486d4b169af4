//! [`Chart`]: Table 1 as grouped bars like the paper's Figure 7 (adaptask
//! beside the figures of the mission's `experiment.yaml`, if it gives any,
//! as a percentage of each one's cases, counts on the bars), and with a sensing-noise sweep a second panel: the
//! selection accuracy against the noise. Drawn with plotters, once for SVG
//! and once for PNG; the PNG's text uses DejaVu Sans embedded in the binary
//! (the `dejavu` crate), so no system font is needed.

use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::ExperimentError;
use crate::table::{Counts, ExperimentTable};

/// One panel's size in pixels.
const PANEL: (u32, u32) = (820, 460);
const OURS: RGBColor = RGBColor(31, 119, 180);
const THEIRS: RGBColor = RGBColor(170, 170, 170);

/// The selection accuracy at one sensing-noise level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AccuracyPoint {
    /// The probability of each perception error.
    pub noise: f64,
    /// Correct selections.
    pub correct: usize,
    /// Decided cases.
    pub decided: usize,
}

impl AccuracyPoint {
    /// Correct over decided (1 when nothing was decided).
    pub fn fraction(&self) -> f64 {
        if self.decided == 0 {
            1.0
        } else {
            self.correct as f64 / self.decided as f64
        }
    }
}

/// An experiment's chart: Table 1, and the accuracy panel when given.
#[derive(Debug, Clone)]
pub struct Chart<'a> {
    table: &'a ExperimentTable,
    accuracy: Vec<AccuracyPoint>,
}

fn rows(c: &Counts) -> [(&'static str, usize); 6] {
    [
        ("completed", c.completed),
        ("failed before", c.failures_before),
        ("failed after", c.failures_after),
        ("right choice", c.adaptation_successes),
        ("wrong choice", c.adaptation_failures),
        ("total", c.total),
    ]
}

fn register_font() {
    static FONT: Once = Once::new();
    FONT.call_once(|| {
        // DejaVu Sans is a valid TrueType font; a failure would show as missing text.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            dejavu::sans::regular(),
        );
    });
}

fn drawing_error(e: impl std::fmt::Display) -> ExperimentError {
    ExperimentError::Invalid {
        path: "chart".into(),
        reason: format!("cannot draw the chart: {e}"),
    }
}

impl ExperimentTable {
    /// Table 1 as an SVG bar chart (see [`Chart`]).
    pub fn svg_chart(&self) -> Result<String, ExperimentError> {
        Chart::new(self).svg()
    }
}

impl<'a> Chart<'a> {
    /// The chart of `table` (Table 1 only).
    pub fn new(table: &'a ExperimentTable) -> Self {
        Self {
            table,
            accuracy: Vec::new(),
        }
    }

    /// Adds the panel of selection accuracy against sensing noise.
    pub fn with_accuracy(mut self, points: Vec<AccuracyPoint>) -> Self {
        self.accuracy = points;
        self
    }

    /// The image size in pixels.
    pub fn size(&self) -> (u32, u32) {
        let panels = if self.accuracy.is_empty() { 1 } else { 2 };
        (PANEL.0 * panels, PANEL.1)
    }

    /// The chart as SVG text.
    pub fn svg(&self) -> Result<String, ExperimentError> {
        register_font();
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, self.size()).into_drawing_area();
            self.draw(&root).map_err(drawing_error)?;
            root.present().map_err(drawing_error)?;
        }
        Ok(out)
    }

    /// The chart as a PNG file's bytes (RGB, 8 bits).
    pub fn png(&self) -> Result<Vec<u8>, ExperimentError> {
        register_font();
        let (w, h) = self.size();
        let mut pixels = vec![0u8; (w * h * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut pixels, (w, h)).into_drawing_area();
            self.draw(&root).map_err(drawing_error)?;
            root.present().map_err(drawing_error)?;
        }
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(drawing_error)?;
        writer.write_image_data(&pixels).map_err(drawing_error)?;
        writer.finish().map_err(drawing_error)?;
        Ok(out)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        root.fill(&WHITE)?;
        if self.accuracy.is_empty() {
            self.draw_table(root)
        } else {
            let (left, right) = root.split_horizontally(PANEL.0);
            self.draw_table(&left)?;
            self.draw_accuracy(&right)
        }
    }

    fn draw_table<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let ours = self.table.counts();
        let ours_rows = rows(&ours);
        let mut caption = format!("Table 1: adaptask ({} cases)", ours.total);
        if let Some(paper) = &self.table.paper {
            caption.push_str(&format!(" beside the {}", paper.label));
        }
        if self.table.sensing_noise > 0.0 {
            caption.push_str(&format!(", noise {}", self.table.sensing_noise));
        }
        let mut chart = ChartBuilder::on(area)
            .caption(caption, ("sans-serif", 20))
            .margin(14)
            .x_label_area_size(34)
            .y_label_area_size(48)
            .build_cartesian_2d(-0.5f64..5.5f64, 0f64..130f64)?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .light_line_style(TRANSPARENT)
            .x_labels(6)
            .x_label_formatter(&|x| {
                let i = x.round();
                if (x - i).abs() < 1e-6 && (0.0..6.0).contains(&i) {
                    ours_rows[i as usize].0.to_string()
                } else {
                    String::new()
                }
            })
            .y_labels(7)
            .y_label_formatter(&|y| {
                if *y <= 100.0 {
                    format!("{y:.0}")
                } else {
                    String::new()
                }
            })
            .y_desc("% of cases")
            .label_style(("sans-serif", 14))
            .draw()?;
        let pct = |n: usize, total: usize| 100.0 * n as f64 / total.max(1) as f64;
        let width = 0.36;
        let mut groups = vec![("adaptask".to_string(), ours_rows, ours.total, OURS)];
        if let Some(paper) = &self.table.paper {
            groups.push((
                paper.label.clone(),
                rows(&paper.counts),
                paper.counts.total,
                THEIRS,
            ));
        }
        let single = groups.len() == 1;
        for (who, rows, total, colour) in groups {
            let offset = if single {
                -width / 2.0
            } else if who == "adaptask" {
                -width
            } else {
                0.0
            };
            chart
                .draw_series(rows.iter().enumerate().map(|(i, (_, n))| {
                    let x0 = i as f64 + offset;
                    Rectangle::new([(x0, 0.0), (x0 + width, pct(*n, total))], colour.filled())
                }))?
                .label(who)
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 6), (x + 12, y + 6)], colour.filled())
                });
            let style = TextStyle::from(("sans-serif", 14).into_font())
                .pos(Pos::new(HPos::Center, VPos::Bottom));
            chart.draw_series(rows.iter().enumerate().map(|(i, (_, n))| {
                let x = i as f64 + offset + width / 2.0;
                Text::new(n.to_string(), (x, pct(*n, total) + 1.0), style.clone())
            }))?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperMiddle)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()
    }

    fn draw_accuracy<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let max_noise = self
            .accuracy
            .iter()
            .map(|p| p.noise)
            .fold(0.0f64, f64::max)
            .max(0.01);
        let mut chart = ChartBuilder::on(area)
            .caption(
                "Selection accuracy against sensing noise P",
                ("sans-serif", 20),
            )
            .margin(14)
            .x_label_area_size(40)
            .y_label_area_size(48)
            .build_cartesian_2d(-0.04 * max_noise..max_noise * 1.06, 0f64..110f64)?;
        chart
            .configure_mesh()
            .light_line_style(TRANSPARENT)
            .x_desc("P (a person missed, or an absent one reported)")
            .y_desc("correct selections, % of decided cases")
            .x_label_formatter(&|x| format!("{x:.2}"))
            .y_label_formatter(&|y| {
                if *y <= 100.0 {
                    format!("{y:.0}")
                } else {
                    String::new()
                }
            })
            .label_style(("sans-serif", 14))
            .draw()?;
        let points: Vec<(f64, f64)> = self
            .accuracy
            .iter()
            .map(|p| (p.noise, 100.0 * p.fraction()))
            .collect();
        chart.draw_series(LineSeries::new(points.clone(), OURS.stroke_width(2)))?;
        chart.draw_series(points.iter().map(|&p| Circle::new(p, 4, OURS.filled())))?;
        let style = TextStyle::from(("sans-serif", 14).into_font())
            .pos(Pos::new(HPos::Center, VPos::Bottom));
        chart.draw_series(self.accuracy.iter().map(|p| {
            Text::new(
                format!("{}/{}", p.correct, p.decided),
                (p.noise, 100.0 * p.fraction() + 1.5),
                style.clone(),
            )
        }))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    fn empty() -> ExperimentTable {
        ExperimentTable {
            cases: Vec::new(),
            tasks: vec!["t".into()],
            observations: Vec::new(),
            alternatives: Vec::new(),
            loaded: Vec::new(),
            hot_deploy: None,
            sensing_noise: 0.0,
            paper: None,
            wall: Duration::ZERO,
            workers: 1,
            timings: crate::table::Timings::default(),
            faults: crate::faults::Faults::default(),
        }
    }

    #[test]
    fn the_figures_of_the_experiment_file_are_drawn_beside_ours_only_when_given() {
        let mut table = empty();
        let svg = table.svg_chart().expect("drawn");
        assert!(svg.starts_with("<svg"), "{svg}");
        assert!(svg.trim_end().ends_with("</svg>"));
        assert!(svg.contains("right choice"), "a group's name");
        assert!(!svg.contains("beside"), "no figures to draw beside ours");
        table.paper = Some(crate::spec::PaperFigures {
            label: "paper (40 in Gazebo)".into(),
            counts: Counts {
                total: 40,
                completed: 33,
                failures_before: 3,
                failures_after: 4,
                adaptation_successes: 37,
                adaptation_failures: 0,
            },
        });
        let svg = table.svg_chart().expect("drawn");
        assert!(svg.contains("\n33\n</text>"), "the paper's completed count");
        assert!(svg.contains("beside the paper (40 in Gazebo)"), "{svg}");
    }

    #[test]
    fn the_png_decodes_to_the_chart_size_with_the_accuracy_panel() {
        let table = empty();
        let chart = Chart::new(&table).with_accuracy(vec![
            AccuracyPoint {
                noise: 0.0,
                correct: 8,
                decided: 8,
            },
            AccuracyPoint {
                noise: 0.2,
                correct: 5,
                decided: 8,
            },
        ]);
        let bytes = chart.png().expect("drawn");
        let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        let mut reader = decoder.read_info().expect("a PNG");
        let mut pixels = vec![0; reader.output_buffer_size().expect("size")];
        let info = reader.next_frame(&mut pixels).expect("a frame");
        assert_eq!((info.width, info.height), chart.size());
        assert_eq!(chart.size(), (2 * PANEL.0, PANEL.1));
        let dark = pixels
            .chunks(3)
            .filter(|p| p.iter().all(|&c| c < 80))
            .count();
        assert!(dark > 1_000, "text and axes are drawn ({dark} dark pixels)");
    }
}
