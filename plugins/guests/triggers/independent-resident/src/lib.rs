//! `trigger-independent-resident`: see `adaptask_plugin_logic::rules::plugins::independent_resident`.

adaptask_guest_support::trigger_plugin!(
    adaptask_plugin_logic::rules::plugins::independent_resident
);
