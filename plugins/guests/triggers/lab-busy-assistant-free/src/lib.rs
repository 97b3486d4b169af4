//! `trigger-lab-busy-assistant-free`: see `adaptask_plugin_logic::rules::plugins::lab_busy_assistant_free`.

adaptask_guest_support::trigger_plugin!(
    adaptask_plugin_logic::rules::plugins::lab_busy_assistant_free
);
