//! `skill-record-activity`: see `adaptask_plugin_logic::skills::actions::RecordActivity`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::RecordActivity);
