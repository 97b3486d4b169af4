//! `skill-dispense-pills`: see `adaptask_plugin_logic::skills::actions::DispensePills`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::DispensePills);
