//! `skill-send-alert`: see `adaptask_plugin_logic::skills::actions::SendAlert`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::SendAlert);
