//! Rules over named objects (their perceived state) and knowledge flags.

use super::verdict;
use crate::env::{TriggerEnv, Verdict};

/// Holds when the object is perceived in `state` ("lab_status is arm-free",
/// "lab_status is arm-busy, not arm-free"); `Err` when the object is not perceived.
pub fn object_in_state(env: &dyn TriggerEnv, object: &str, state: &str) -> Result<Verdict, String> {
    let info = env
        .object_state(object)
        .ok_or_else(|| format!("object `{object}` is not perceived"))?;
    Ok(if info.state == state {
        verdict(true, format!("{object} is {state}"))
    } else {
        verdict(false, format!("{object} is {}, not {state}", info.state))
    })
}

/// Holds when the knowledge fact `key` is `true` ("visitor.needs_help is
/// true", "... is false", "... is absent").
pub fn flag(env: &dyn TriggerEnv, key: &str) -> Verdict {
    match env.knowledge(key) {
        Some(value) => verdict(value == "true", format!("{key} is {value}")),
        None => verdict(false, format!("{key} is absent")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::test_env::Facts;

    #[test]
    fn object_state_matches_or_names_what_it_is() {
        let env = Facts::new().object("lab_status", "arm-busy");
        assert_eq!(
            object_in_state(&env, "lab_status", "arm-busy"),
            Ok(verdict(true, "lab_status is arm-busy".into()))
        );
        assert_eq!(
            object_in_state(&env, "lab_status", "arm-free"),
            Ok(verdict(
                false,
                "lab_status is arm-busy, not arm-free".into()
            ))
        );
        assert_eq!(
            object_in_state(&env, "entrance_post", "free"),
            Err("object `entrance_post` is not perceived".into())
        );
    }

    #[test]
    fn flag_is_true_only_for_true() {
        let env = Facts::new()
            .fact("visitor.needs_help", "true")
            .fact("guest.needs_help", "yes");
        assert_eq!(
            flag(&env, "visitor.needs_help"),
            verdict(true, "visitor.needs_help is true".into())
        );
        assert_eq!(
            flag(&env, "guest.needs_help"),
            verdict(false, "guest.needs_help is yes".into())
        );
        assert_eq!(
            flag(&env, "other.needs_help"),
            verdict(false, "other.needs_help is absent".into())
        );
    }
}
