//! `skill-pick-place`: see `adaptask_plugin_logic::skills::pick_place`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::pick_place::PickPlace);
