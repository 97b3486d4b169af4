//! The skill plugins that are one data action ([`ActSkill`] with a default
//! verb), and `skill-measure-vital-sign` (an action, then a note).
//!
//! | plugin | type | verb |
//! |---|---|---|
//! | `skill-dispense-pills` | [`DispensePills`] | `dispense` |
//! | `skill-scan-barcode` | [`ScanBarcode`] | `scan` |
//! | `skill-load-analyzer` | [`LoadAnalyzer`] | `load` |
//! | `skill-pour-water` | [`PourWater`] | `pour` |
//! | `skill-disinfect-actuators` | [`DisinfectActuators`] | `disinfect` |
//! | `skill-sterilize` | [`Sterilize`] | `sterilize` |
//! | `skill-uv-disinfect` | [`UvDisinfect`] | `uv_disinfect` |
//! | `skill-record-activity` | [`RecordActivity`] | `record` |
//! | `skill-update-record` | [`UpdateRecord`] | `update` |
//! | `skill-send-alert` | [`SendAlert`] | `alert` |
//! | `skill-send-notification` | [`SendNotification`] | `notify` |
//! | `skill-show-pictures` | [`ShowPictures`] | `show` |
//! | `skill-display-route` | [`DisplayRoute`] | `display` |
//! | `skill-measure-vital-sign` | [`MeasureVitalSign`] | `measure`, then `vitals.<object>` = `measured at <t> s` |

use super::SkillLogic;
use super::act::{Act, ActSkill, Verb, verb};
use super::clock::stamp;
use crate::env::{Param, SkillEnv, Status};
use crate::params;

/// Defines a [`Verb`] marker and the [`ActSkill`] plugin type using it.
macro_rules! act_skills {
    ($($(#[$doc:meta])* $skill:ident, $marker:ident = $verb:literal;)*) => {$(
        #[doc = concat!("The verb `", $verb, "`.")]
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub struct $marker;
        impl Verb for $marker {
            const VERB: &'static str = $verb;
        }
        $(#[$doc])*
        pub type $skill = ActSkill<$marker>;
    )*};
}

act_skills! {
    /// `skill-dispense-pills`: `act(dispense, object)`.
    DispensePills, Dispense = "dispense";
    /// `skill-scan-barcode`: `act(scan, object)`.
    ScanBarcode, Scan = "scan";
    /// `skill-load-analyzer`: `act(load, object)`.
    LoadAnalyzer, Load = "load";
    /// `skill-pour-water`: `act(pour, object)`.
    PourWater, Pour = "pour";
    /// `skill-disinfect-actuators`: `act(disinfect, object)`.
    DisinfectActuators, Disinfect = "disinfect";
    /// `skill-sterilize`: `act(sterilize, object)`.
    Sterilize, SterilizeVerb = "sterilize";
    /// `skill-uv-disinfect`: `act(uv_disinfect, object)`.
    UvDisinfect, UvDisinfectVerb = "uv_disinfect";
    /// `skill-record-activity`: `act(record, object)`.
    RecordActivity, Record = "record";
    /// `skill-update-record`: `act(update, object)`.
    UpdateRecord, Update = "update";
    /// `skill-send-alert`: `act(alert, object)`.
    SendAlert, Alert = "alert";
    /// `skill-send-notification`: `act(notify, object)`.
    SendNotification, Notify = "notify";
    /// `skill-show-pictures`: `act(show, object)`.
    ShowPictures, Show = "show";
    /// `skill-display-route`: `act(display, object)`.
    DisplayRoute, Display = "display";
}

/// `skill-measure-vital-sign`: `act(measure, object)`; on success stores
/// `vitals.<object>` = `measured at <t> s`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MeasureVitalSign {
    act: Act,
    object: String,
}

impl MeasureVitalSign {
    /// Notes the measurement when the action has just succeeded.
    fn noted(&self, env: &mut dyn SkillEnv, status: Status) -> Status {
        if status == Status::Success {
            let note = format!("measured at {}", stamp(env.now()));
            env.set_knowledge(&format!("vitals.{}", self.object), &note);
        }
        status
    }
}

impl SkillLogic for MeasureVitalSign {
    fn start(env: &mut dyn SkillEnv, p: &[Param]) -> (Self, Status) {
        // An action is never done on the tick that starts it: nothing to note yet.
        let ((act, status), object) = match params::required(p, "object") {
            Ok(object) => (Act::start(env, verb(p, "measure"), object), object.into()),
            Err(e) => (Act::invalid(env, &e), String::new()),
        };
        (Self { act, object }, status)
    }

    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        if let Act::Finished(s) = self.act {
            return s;
        }
        let status = self.act.tick(env);
        self.noted(env, status)
    }

    fn halt(&mut self, _env: &mut dyn SkillEnv) {}
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::Action;
    use crate::skills::test_env::{Robot, params};

    type Start = fn(&mut dyn SkillEnv, &[Param]) -> Status;

    fn start<S: SkillLogic>(env: &mut dyn SkillEnv, p: &[Param]) -> Status {
        S::start(env, p).1
    }

    #[test]
    fn every_action_plugin_acts_with_its_verb() {
        let cases: [(Start, &str); 13] = [
            (start::<DispensePills>, "dispense"),
            (start::<ScanBarcode>, "scan"),
            (start::<LoadAnalyzer>, "load"),
            (start::<PourWater>, "pour"),
            (start::<DisinfectActuators>, "disinfect"),
            (start::<Sterilize>, "sterilize"),
            (start::<UvDisinfect>, "uv_disinfect"),
            (start::<RecordActivity>, "record"),
            (start::<UpdateRecord>, "update"),
            (start::<SendAlert>, "alert"),
            (start::<SendNotification>, "notify"),
            (start::<ShowPictures>, "show"),
            (start::<DisplayRoute>, "display"),
        ];
        for (start, verb) in cases {
            let mut r = Robot::default();
            assert_eq!(
                start(&mut r, &params(&[("object", "thing")])),
                Status::Running
            );
            assert_eq!(r.commands, [format!("act {verb} thing")]);
        }
    }

    #[test]
    fn measure_notes_the_time_on_success_only() {
        let mut r = Robot::default();
        let p = params(&[("object", "heart_rate")]);
        let (mut s, st) = MeasureVitalSign::start(&mut r, &p);
        assert_eq!(st, Status::Running);
        assert_eq!(r.commands, ["act measure heart_rate"]);
        r.time = 42.1;
        assert_eq!(s.tick(&mut r), Status::Running);
        assert!(r.facts.is_empty());
        r.action = Some(Action::Done);
        assert_eq!(s.tick(&mut r), Status::Success);
        assert_eq!(
            r.facts.get("vitals.heart_rate").map(String::as_str),
            Some("measured at 42.1 s")
        );
        r.time = 50.0;
        assert_eq!(s.tick(&mut r), Status::Success);
        assert_eq!(
            r.facts.get("vitals.heart_rate").map(String::as_str),
            Some("measured at 42.1 s"),
            "noted once"
        );

        let mut r = Robot::default();
        let (mut s, _) = MeasureVitalSign::start(&mut r, &p);
        r.action = Some(Action::Failed("no patient in reach".into()));
        assert_eq!(s.tick(&mut r), Status::Failure);
        assert!(r.facts.is_empty());
        assert_eq!(MeasureVitalSign::start(&mut r, &[]).1, Status::Failure);
    }
}
