//! `skill-load-analyzer`: see `adaptask_plugin_logic::skills::actions::LoadAnalyzer`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::LoadAnalyzer);
