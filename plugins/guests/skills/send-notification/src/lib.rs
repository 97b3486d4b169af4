//! `skill-send-notification`: see `adaptask_plugin_logic::skills::actions::SendNotification`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::SendNotification);
