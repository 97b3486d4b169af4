//! The key layout: `adaptask/<mission>/<participant>/…`, where a
//! participant is `coordinator`, `simulator`, a robot id or an operator's
//! name. The *sender* is always the participant segment of the key it puts
//! on, so an access rule per participant (item 4 of issue 16: a certificate
//! may put only under its own name) pins every message to its sender.
//!
//! | key | what |
//! |---|---|
//! | `adaptask/<m>/<from>/to/<to>` | a bus message from `from` to `to` |
//! | `adaptask/<m>/<p>/alive` | `p`'s liveliness token |
//! | `adaptask/<m>/simulator/world` | world states (superseded every step) |
//! | `adaptask/<m>/simulator/events` | simulation events |
//! | `adaptask/<m>/<robot>/commands` | a robot's commands to the simulator |
//! | `adaptask/<m>/coordinator/start` | the simulator may start its clock |
//! | `adaptask/<m>/status` | the coordinator's status, JSON |

use adaptask_protocol::Address;

/// The first segment of every key.
pub const ROOT: &str = "adaptask";
/// The coordinator's participant name.
pub const COORDINATOR: &str = "coordinator";
/// The simulator's participant name.
pub const SIMULATOR: &str = "simulator";

/// Whether `name` can be one segment of a key (a mission or participant
/// name): not empty, no `/`, none of Zenoh's reserved `* $ ? #`.
pub fn valid_segment(name: &str) -> bool {
    !name.is_empty()
        && !name
            .chars()
            .any(|c| matches!(c, '/' | '*' | '$' | '?' | '#') || c.is_whitespace())
}

/// A bus address's participant name.
pub fn participant(address: &Address) -> &str {
    match address {
        Address::Coordinator => COORDINATOR,
        Address::Robot(id) => id,
    }
}

/// The address of participant `name` on the bus.
pub fn address(name: &str) -> Address {
    if name == COORDINATOR {
        Address::Coordinator
    } else {
        Address::robot(name)
    }
}

/// A bus message from `from` to `to`.
pub fn message(mission: &str, from: &str, to: &str) -> String {
    format!("{ROOT}/{mission}/{from}/to/{to}")
}

/// Every bus message to `to`.
pub fn inbox(mission: &str, to: &str) -> String {
    format!("{ROOT}/{mission}/*/to/{to}")
}

/// The sender of a message key (`adaptask/<m>/<from>/to/<to>`).
pub fn sender(key: &str) -> Option<&str> {
    let mut parts = key.split('/');
    match (parts.next(), parts.next(), parts.next(), parts.next()) {
        (Some(ROOT), Some(_), Some(from), Some("to")) => Some(from),
        _ => None,
    }
}

/// The mission of any key under [`ROOT`].
pub fn mission_of(key: &str) -> Option<&str> {
    let mut parts = key.split('/');
    match (parts.next(), parts.next()) {
        (Some(ROOT), Some(mission)) => Some(mission),
        _ => None,
    }
}

/// Participant `name`'s liveliness token.
pub fn alive(mission: &str, name: &str) -> String {
    format!("{ROOT}/{mission}/{name}/alive")
}

/// Every participant's liveliness token in `mission`.
pub fn everyone_alive(mission: &str) -> String {
    format!("{ROOT}/{mission}/*/alive")
}

/// The participant of a liveliness key (`adaptask/<m>/<p>/alive`).
pub fn alive_participant(key: &str) -> Option<&str> {
    let mut parts = key.split('/');
    match (parts.next(), parts.next(), parts.next(), parts.next()) {
        (Some(ROOT), Some(_), Some(name), Some("alive")) => Some(name),
        _ => None,
    }
}

/// The world states.
pub fn world(mission: &str) -> String {
    format!("{ROOT}/{mission}/{SIMULATOR}/world")
}

/// The simulation events.
pub fn events(mission: &str) -> String {
    format!("{ROOT}/{mission}/{SIMULATOR}/events")
}

/// Robot `robot`'s commands.
pub fn commands(mission: &str, robot: &str) -> String {
    format!("{ROOT}/{mission}/{robot}/commands")
}

/// Every robot's commands.
pub fn all_commands(mission: &str) -> String {
    format!("{ROOT}/{mission}/*/commands")
}

/// The robot of a command key (`adaptask/<m>/<robot>/commands`).
pub fn commander(key: &str) -> Option<&str> {
    let mut parts = key.split('/');
    match (parts.next(), parts.next(), parts.next(), parts.next()) {
        (Some(ROOT), Some(_), Some(robot), Some("commands")) => Some(robot),
        _ => None,
    }
}

/// The start signal for the simulator's clock.
pub fn start(mission: &str) -> String {
    format!("{ROOT}/{mission}/{COORDINATOR}/start")
}

/// The coordinator's status (JSON).
pub fn status(mission: &str) -> String {
    format!("{ROOT}/{mission}/status")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_name_their_sender_and_parse_back() {
        let key = message("food-delivery", "turtlebot1", COORDINATOR);
        assert_eq!(key, "adaptask/food-delivery/turtlebot1/to/coordinator");
        assert_eq!(sender(&key), Some("turtlebot1"));
        assert_eq!(mission_of(&key), Some("food-delivery"));
        assert_eq!(
            alive_participant(&alive("m", "simulator")),
            Some("simulator")
        );
        assert_eq!(commander(&commands("m", "r2")), Some("r2"));
        assert_eq!(sender(&world("m")), None);
        assert!(valid_segment("turtlebot_1"));
        for bad in ["", "a/b", "a*", "$x", "a b", "q?", "#"] {
            assert!(!valid_segment(bad), "{bad:?}");
        }
        assert_eq!(
            address(participant(&Address::robot("r1"))),
            Address::robot("r1")
        );
        assert_eq!(address(COORDINATOR), Address::Coordinator);
    }
}
