//! `skill-log-event`: see `adaptask_plugin_logic::skills::record::LogEvent`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::record::LogEvent);
