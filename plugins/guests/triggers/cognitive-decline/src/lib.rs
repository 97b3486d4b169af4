//! `trigger-cognitive-decline`: see `adaptask_plugin_logic::rules::plugins::cognitive_decline`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::rules::plugins::cognitive_decline);
