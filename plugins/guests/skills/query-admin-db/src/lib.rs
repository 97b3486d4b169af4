//! `skill-query-admin-db`: see `adaptask_plugin_logic::skills::record::QueryAdminDb`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::record::QueryAdminDb);
