//! `skill-measure-vital-sign`: see `adaptask_plugin_logic::skills::actions::MeasureVitalSign`.

adaptask_guest_support::skill_plugin!(adaptask_plugin_logic::skills::actions::MeasureVitalSign);
