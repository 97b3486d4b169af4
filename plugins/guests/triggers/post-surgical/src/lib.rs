//! `trigger-post-surgical`: see `adaptask_plugin_logic::rules::plugins::post_surgical`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::rules::plugins::post_surgical);
