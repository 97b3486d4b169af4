//! Rules over a patient's clinical record in the knowledge base:
//! `<patient>.conditions` (comma-separated condition names, e.g.
//! `diabetes,heart_failure`) and `<patient>.mobility` (see [`crate::clinical`]).

use super::verdict;
use crate::clinical::Mobility;
use crate::env::{TriggerEnv, Verdict};

/// The knowledge-base key of a patient's conditions.
pub fn conditions_key(patient: &str) -> String {
    format!("{patient}.conditions")
}

/// What the record says about a patient's conditions.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Conditions {
    /// No `<patient>.conditions` fact.
    Absent,
    /// The fact lists these names (trimmed, empty entries dropped; possibly none).
    Listed(Vec<String>),
}

impl Conditions {
    /// Parses a `<patient>.conditions` value.
    pub fn parse(value: &str) -> Self {
        Self::Listed(
            value
                .split(',')
                .map(str::trim)
                .filter(|c| !c.is_empty())
                .map(str::to_string)
                .collect(),
        )
    }

    /// The listed names (none when absent).
    pub fn names(&self) -> &[String] {
        match self {
            Self::Absent => &[],
            Self::Listed(names) => names,
        }
    }

    /// Whether `condition` is listed.
    pub fn lists(&self, condition: &str) -> bool {
        self.names().iter().any(|c| c == condition)
    }
}

/// The patient's conditions from the record.
pub fn conditions(env: &dyn TriggerEnv, patient: &str) -> Conditions {
    env.knowledge(&conditions_key(patient))
        .map_or(Conditions::Absent, |v| Conditions::parse(&v))
}

/// What the record shows, for a reason: `diabetes, heart_failure`, or why
/// there is nothing to show.
fn seen(key: &str, conditions: &Conditions) -> String {
    match conditions {
        Conditions::Absent => format!("{key} is absent"),
        Conditions::Listed(names) if names.is_empty() => format!("{key} is empty"),
        Conditions::Listed(names) => format!("{key} lists {}", names.join(", ")),
    }
}

/// Holds when `<patient>.conditions` lists `condition`
/// ("inpatient.conditions lists diabetes").
pub fn lists(env: &dyn TriggerEnv, patient: &str, condition: &str) -> Verdict {
    let key = conditions_key(patient);
    let found = conditions(env, patient);
    if found.lists(condition) {
        verdict(true, format!("{key} lists {condition}"))
    } else {
        verdict(false, format!("{}, not {condition}", seen(&key, &found)))
    }
}

/// Holds when `<patient>.conditions` lists any of `wanted`
/// ("resident.conditions lists diabetes").
pub fn lists_any(env: &dyn TriggerEnv, patient: &str, wanted: &[&str]) -> Verdict {
    let key = conditions_key(patient);
    let found = conditions(env, patient);
    match wanted.iter().find(|c| found.lists(c)) {
        Some(condition) => verdict(true, format!("{key} lists {condition}")),
        None => verdict(
            false,
            format!("{}, none of {}", seen(&key, &found), wanted.join(", ")),
        ),
    }
}

/// Holds when `<patient>.conditions` is absent or lists nothing.
pub fn lists_nothing(env: &dyn TriggerEnv, patient: &str) -> Verdict {
    let key = conditions_key(patient);
    let found = conditions(env, patient);
    verdict(found.names().is_empty(), seen(&key, &found))
}

/// Holds when the patient's mobility is one of `any_of`
/// ("resident.mobility is needs-help"); `Err` naming the key when the record
/// has no (valid) mobility.
pub fn mobility_is(
    env: &dyn TriggerEnv,
    patient: &str,
    any_of: &[Mobility],
) -> Result<Verdict, String> {
    let mobility = env.mobility(patient)?;
    Ok(verdict(
        any_of.contains(&mobility),
        format!("{patient}.mobility is {}", mobility.as_str()),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::test_env::Facts;

    #[test]
    fn parses_lists_with_spaces_and_empty_entries() {
        assert_eq!(
            Conditions::parse(" diabetes, ,heart_failure,"),
            Conditions::Listed(vec!["diabetes".into(), "heart_failure".into()])
        );
        assert!(Conditions::parse("").names().is_empty());
        assert!(!Conditions::Absent.lists("diabetes"));
        assert!(
            !Conditions::parse("diabetes_type_2").lists("diabetes"),
            "whole names only"
        );
    }

    #[test]
    fn lists_one_condition() {
        let env = Facts::new().fact("inpatient.conditions", "diabetes,heart_failure");
        assert_eq!(
            lists(&env, "inpatient", "diabetes"),
            verdict(true, "inpatient.conditions lists diabetes".into())
        );
        assert_eq!(
            lists(&env, "inpatient", "post_surgical"),
            verdict(
                false,
                "inpatient.conditions lists diabetes, heart_failure, not post_surgical".into()
            )
        );
        assert_eq!(
            lists(&Facts::new(), "inpatient", "diabetes"),
            verdict(false, "inpatient.conditions is absent, not diabetes".into())
        );
    }

    #[test]
    fn lists_any_of_several() {
        let env = Facts::new().fact("resident.conditions", "asthma,diabetes");
        assert_eq!(
            lists_any(&env, "resident", &["heart_failure", "diabetes"]),
            verdict(true, "resident.conditions lists diabetes".into())
        );
        assert_eq!(
            lists_any(&env, "resident", &["heart_failure", "copd"]),
            verdict(
                false,
                "resident.conditions lists asthma, diabetes, none of heart_failure, copd".into()
            )
        );
    }

    #[test]
    fn lists_nothing_when_absent_or_empty() {
        assert_eq!(
            lists_nothing(&Facts::new(), "resident"),
            verdict(true, "resident.conditions is absent".into())
        );
        let empty = Facts::new().fact("resident.conditions", " ");
        assert_eq!(
            lists_nothing(&empty, "resident"),
            verdict(true, "resident.conditions is empty".into())
        );
        let some = Facts::new().fact("resident.conditions", "diabetes");
        assert_eq!(
            lists_nothing(&some, "resident"),
            verdict(false, "resident.conditions lists diabetes".into())
        );
    }

    #[test]
    fn mobility_is_one_of() {
        let env = Facts::new().fact("resident.mobility", "bedridden");
        let help = [Mobility::NeedsHelp, Mobility::Bedridden];
        assert_eq!(
            mobility_is(&env, "resident", &help),
            Ok(verdict(true, "resident.mobility is bedridden".into()))
        );
        assert_eq!(
            mobility_is(&env, "resident", &[Mobility::SelfSufficient]).map(|v| v.holds),
            Ok(false)
        );
        let err = mobility_is(&Facts::new(), "resident", &help).expect_err("no record");
        assert!(err.contains("resident.mobility"), "{err}");
    }
}
