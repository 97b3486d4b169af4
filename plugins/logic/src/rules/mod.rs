//! Generic trigger rules: small checks over the clinical record, the people
//! perceived in a room, the state of named objects and knowledge flags, each
//! answering with a [`Verdict`] whose reason names what it saw. The trigger
//! plugins of the mission catalogue ([`plugins`]) are one rule, or a
//! conjunction ([`and`]) or negation ([`not`]) of rules, with their parameters.
//!
//! - [`record`] — the record lists a condition, any of conditions, none; mobility is / is not
//! - [`presence`] — a person of a kind is in a room
//! - [`state`] — an object is in a state; a knowledge flag is `true`
//! - [`plugins`] — one function per trigger plugin of the catalogue

pub mod plugins;
pub mod presence;
pub mod record;
pub mod state;

use crate::env::Verdict;

/// A verdict from its parts.
pub fn verdict(holds: bool, reason: String) -> Verdict {
    Verdict { holds, reason }
}

/// Both checks hold. The second runs only when the first holds (so a check
/// that cannot decide matters only when it decides the answer); the reason is
/// the first's when it fails, else both reasons joined with `, `.
pub fn and(
    first: Result<Verdict, String>,
    second: impl FnOnce() -> Result<Verdict, String>,
) -> Result<Verdict, String> {
    let first = first?;
    if !first.holds {
        return Ok(first);
    }
    let second = second()?;
    Ok(verdict(
        second.holds,
        format!("{}, {}", first.reason, second.reason),
    ))
}

/// The check does not hold; the reason (what was seen) is unchanged.
pub fn not(check: Result<Verdict, String>) -> Result<Verdict, String> {
    check.map(|v| verdict(!v.holds, v.reason))
}

#[cfg(test)]
pub(crate) mod test_env;

#[cfg(test)]
mod tests {
    use super::*;

    fn v(holds: bool, reason: &str) -> Result<Verdict, String> {
        Ok(verdict(holds, reason.into()))
    }

    #[test]
    fn and_short_circuits_and_joins_reasons() {
        assert_eq!(
            and(v(true, "a"), || v(true, "b")),
            v(true, "a, b"),
            "both hold"
        );
        assert_eq!(and(v(true, "a"), || v(false, "b")), v(false, "a, b"));
        assert_eq!(
            and(v(false, "a"), || panic!("not evaluated")),
            v(false, "a")
        );
        assert_eq!(
            and(v(true, "a"), || Err("cannot tell".into())),
            Err("cannot tell".into())
        );
        assert_eq!(
            and(v(false, "a"), || Err("cannot tell".into())),
            v(false, "a"),
            "an undecidable second check does not matter when the first fails"
        );
        assert_eq!(
            and(Err("no record".into()), || v(true, "b")),
            Err("no record".into())
        );
    }

    #[test]
    fn not_flips_the_answer_and_keeps_the_reason() {
        assert_eq!(not(v(true, "seen")), v(false, "seen"));
        assert_eq!(not(v(false, "seen")), v(true, "seen"));
        assert_eq!(not(Err("x".into())), Err("x".into()));
    }
}
