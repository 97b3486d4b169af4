//! `skill-query-lab-status`: see `adaptask_plugin_logic::skills::record::QueryLabStatus`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::record::QueryLabStatus);
