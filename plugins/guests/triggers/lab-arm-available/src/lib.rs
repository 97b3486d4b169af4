//! `trigger-lab-arm-available`: see `adaptask_plugin_logic::rules::plugins::lab_arm_available`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::rules::plugins::lab_arm_available);
