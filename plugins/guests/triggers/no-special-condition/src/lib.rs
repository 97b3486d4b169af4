//! `trigger-no-special-condition`: see `adaptask_plugin_logic::rules::plugins::no_special_condition`.

adaptask_guest_support::trigger_plugin!(
    adaptask_plugin_logic::rules::plugins::no_special_condition
);
