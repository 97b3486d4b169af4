//! `skill-show-pictures`: see `adaptask_plugin_logic::skills::actions::ShowPictures`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::ShowPictures);
