//! `trigger-bedridden-alone`: see `adaptask_plugin_logic::triggers::bedridden_alone`.

adaptask_guest_support::trigger_plugin!(adaptask_plugin_logic::triggers::bedridden_alone);
