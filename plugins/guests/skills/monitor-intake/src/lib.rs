//! `skill-monitor-intake`: see `adaptask_plugin_logic::skills::waits::MonitorIntake`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::waits::MonitorIntake);
