//! `skill-disinfect-actuators`: see `adaptask_plugin_logic::skills::actions::DisinfectActuators`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::DisinfectActuators);
