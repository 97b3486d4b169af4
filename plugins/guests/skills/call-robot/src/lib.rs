//! `skill-call-robot`: see `adaptask_plugin_logic::skills::call_robot`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::call_robot::CallRobot);
