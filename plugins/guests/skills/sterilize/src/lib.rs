//! `skill-sterilize`: see `adaptask_plugin_logic::skills::actions::Sterilize`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::Sterilize);
