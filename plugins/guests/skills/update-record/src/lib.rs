//! `skill-update-record`: see `adaptask_plugin_logic::skills::actions::UpdateRecord`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::UpdateRecord);
