//! `skill-check-availability`: see `adaptask_plugin_logic::skills::record::CheckAvailability`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::record::CheckAvailability);
