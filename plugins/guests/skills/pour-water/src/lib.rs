//! `skill-pour-water`: see `adaptask_plugin_logic::skills::actions::PourWater`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::PourWater);
