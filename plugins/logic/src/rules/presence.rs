//! Rules over the people perceived in a room, by kind (the simulation's kind
//! names: `nurse`, `technician`, `visitor`, ...).

use super::verdict;
use crate::env::{TriggerEnv, Verdict};

/// Holds when at least one person of `kind` is in `room` ("1 nurse in
/// patient_room", "no nurse in patient_room"); `Err` when there is no such room.
pub fn kind_in_room(env: &dyn TriggerEnv, room: &str, kind: &str) -> Result<Verdict, String> {
    let n = env.count_kind_in_room(room, kind)?;
    let reason = match n {
        0 => format!("no {kind} in {room}"),
        1 => format!("1 {kind} in {room}"),
        n => format!("{n} people of kind {kind} in {room}"),
    };
    Ok(verdict(n > 0, reason))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::test_env::Facts;

    #[test]
    fn counts_people_of_the_kind_only() {
        let env = Facts::new()
            .person("patient_room", "inpatient", "inpatient")
            .person("patient_room", "nurse_1", "nurse");
        assert_eq!(
            kind_in_room(&env, "patient_room", "nurse"),
            Ok(verdict(true, "1 nurse in patient_room".into()))
        );
        assert_eq!(
            kind_in_room(&env, "patient_room", "technician"),
            Ok(verdict(false, "no technician in patient_room".into()))
        );
        let two = env.person("patient_room", "nurse_2", "nurse");
        assert_eq!(
            kind_in_room(&two, "patient_room", "nurse").map(|v| v.reason),
            Ok("2 people of kind nurse in patient_room".into())
        );
        assert_eq!(
            kind_in_room(&two, "attic", "nurse"),
            Err("no room `attic`".into())
        );
    }
}
