//! The live log of `adaptask run`: one readable line per event of the
//! runtime, stamped with simulated time and naming the robot it is about.

use std::fmt;

use adaptask_run::log_clock::sim_time;

use tracing::{Event, Level, Subscriber};
use tracing_subscriber::fmt::format::Writer;
use tracing_subscriber::fmt::{FmtContext, FormatEvent, FormatFields, FormattedFields};
use tracing_subscriber::registry::LookupSpan;

/// `[  12.35 s] turtlebot1 starts task=navigate_to_kitchen skill=navigate`.
pub struct RunFormat;

impl<S, N> FormatEvent<S, N> for RunFormat
where
    S: Subscriber + for<'a> LookupSpan<'a>,
    N: for<'a> FormatFields<'a> + 'static,
{
    fn format_event(
        &self,
        ctx: &FmtContext<'_, S, N>,
        mut writer: Writer<'_>,
        event: &Event<'_>,
    ) -> fmt::Result {
        write!(writer, "[{:>8.2} s] ", sim_time())?;
        match *event.metadata().level() {
            Level::ERROR => write!(writer, "ERROR ")?,
            Level::WARN => write!(writer, "warning ")?,
            _ => {}
        }
        if let Some(scope) = ctx.event_scope() {
            for span in scope.from_root() {
                if !matches!(span.name(), "robot" | "mission") {
                    continue;
                }
                let extensions = span.extensions();
                if let Some(fields) = extensions.get::<FormattedFields<N>>() {
                    let text = fields.fields.as_str();
                    let name = text
                        .split_whitespace()
                        .find_map(|f| f.strip_prefix("id=").or(f.strip_prefix("mission=")))
                        .unwrap_or(text);
                    if !name.is_empty() {
                        write!(writer, "{name}: ")?;
                    }
                }
            }
        }
        ctx.field_format().format_fields(writer.by_ref(), event)?;
        writeln!(writer)
    }
}
