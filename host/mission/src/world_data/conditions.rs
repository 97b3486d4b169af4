//! The conditions an action of `map.yaml` may put on who takes it and on the
//! robot involved (`who:`, `robot:`), the drawn `duration_s: [min, max]`
//! and the list form of `by:`, parsed and checked with located errors.
//!
//! ```yaml
//! - name: take
//!   object: meal
//!   by: [inpatient, visitor, nurse]
//!   who:                                 # in order of preference
//!     - { kind: inpatient, status: [self-sufficient], posture: [standing, by-table], approach: true }
//!     - { kind: [visitor, nurse], in_room: patient_room, still: false }
//!   robot: { at: patient_table, within_m: 0.6 }
//!   duration_s: [2, 5]
//! ```

use marked_yaml::{Span, Spanned};
use serde::{Deserialize, Serialize};

use crate::raw::S;

/// The equipment a robot model may have (`robot: { has: [...] }`); the
/// simulation's models say which they carry.
pub const EQUIPMENT: &[&str] = &["tray", "arm"];

/// The clinical states a person may be in (`who: { status: [...] }`).
pub const STATUSES: &[&str] = &["self-sufficient", "needs-help", "bedridden"];

/// The postures of a person (`who: { posture: [...] }`).
pub const POSTURES: &[&str] = &["standing", "in-bed", "by-table"];

/// How close to a place a robot must stand for `robot: { at }` when
/// `within_m` is absent, metres (the simulation's reach of `near`).
pub const DEFAULT_WITHIN_M: f64 = 1.5;

/// Who may take a person's action: an entry of `who:`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PersonCondition {
    /// The kinds of person (`kind:`, one or a list).
    pub kinds: Vec<String>,
    /// Their clinical state, one of these (empty: any).
    pub status: Vec<String>,
    /// Their posture, one of these (empty: any).
    pub posture: Vec<String>,
    /// The room they must be in.
    pub in_room: Option<String>,
    /// Whether they must stand still (not walking); default `true`.
    pub still: bool,
    /// `true`: a person who meets the entry but lies in bed gets up and
    /// walks to the robot at hand when nobody may take the action.
    pub approach: bool,
}

/// What the robot must be or have (`robot:`): the acting robot of a
/// robot's action, the robot at hand of a person's.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RobotCondition {
    /// Equipment of its model it must have (`tray`, `arm`).
    pub has: Vec<String>,
    /// A place it must stand still at (within `within_m`).
    pub at: Option<String>,
    /// How close to `at`, metres.
    pub within_m: f64,
    /// `true`: it drove to `at` on its own command (arrived at a goal
    /// within `within_m` of it), rather than merely standing there.
    pub arrived: bool,
    /// `true`: it holds the object.
    pub holds: bool,
}

/// A scalar or a list of scalars, each located.
#[derive(Debug)]
pub(crate) struct Words(pub Vec<S>);

impl Words {
    fn spanned(node: Spanned<OneOrMany>) -> (Span, Self) {
        let span = *node.span();
        let words = match (*node).clone() {
            OneOrMany::One(text) => vec![S::new(span, text)],
            OneOrMany::Many(list) => list,
        };
        (span, Words(words))
    }

    /// The words joined by `, `.
    pub fn joined(&self) -> String {
        self.0
            .iter()
            .map(|w| w.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    }
}

impl<'de> Deserialize<'de> for Words {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        Ok(Words::spanned(Spanned::deserialize(deserializer)?).1)
    }
}

#[derive(Debug, Clone)]
enum OneOrMany {
    One(String),
    Many(Vec<S>),
}

impl<'de> Deserialize<'de> for OneOrMany {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visit;
        impl<'de> serde::de::Visitor<'de> for Visit {
            type Value = OneOrMany;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a name or a list of names")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<OneOrMany, E> {
                Ok(OneOrMany::One(v.to_string()))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<OneOrMany, A::Error> {
                let mut out = Vec::new();
                while let Some(item) = seq.next_element::<S>()? {
                    out.push(item);
                }
                Ok(OneOrMany::Many(out))
            }
        }
        deserializer.deserialize_any(Visit)
    }
}

/// `duration_s` as written: seconds, or `[min, max]` to draw from.
#[derive(Debug)]
pub(crate) struct RawDuration {
    pub span: Span,
    pub min: f64,
    pub max: Option<f64>,
}

impl<'de> Deserialize<'de> for RawDuration {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let (span, words) = Words::spanned(Spanned::deserialize(deserializer)?);
        let number = |w: &S| {
            w.parse::<f64>().map_err(|_| {
                serde::de::Error::custom(format!(
                    "`duration_s`: `{}` is not a number of seconds",
                    w.as_str()
                ))
            })
        };
        match words.0.as_slice() {
            [one] => Ok(Self {
                span,
                min: number(one)?,
                max: None,
            }),
            [lo, hi] => Ok(Self {
                span,
                min: number(lo)?,
                max: Some(number(hi)?),
            }),
            _ => Err(serde::de::Error::custom(
                "`duration_s` is seconds, or `[min, max]` seconds to draw from",
            )),
        }
    }
}

/// An entry of `who:` as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPerson {
    pub kind: Words,
    pub status: Option<Words>,
    pub posture: Option<Words>,
    pub in_room: Option<S>,
    pub still: Option<Spanned<bool>>,
    pub approach: Option<Spanned<bool>>,
}

/// `robot:` as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRobot {
    pub has: Option<Words>,
    pub at: Option<S>,
    pub within_m: Option<Spanned<f64>>,
    pub arrived: Option<Spanned<bool>>,
    pub holds: Option<Spanned<bool>>,
}

fn texts(words: Option<&Words>) -> Vec<String> {
    words
        .iter()
        .flat_map(|w| w.0.iter())
        .map(|s| s.to_string())
        .collect()
}

pub(crate) fn person(raw: &RawPerson) -> PersonCondition {
    PersonCondition {
        kinds: texts(Some(&raw.kind)),
        status: texts(raw.status.as_ref()),
        posture: texts(raw.posture.as_ref()),
        in_room: raw.in_room.as_ref().map(|r| r.to_string()),
        still: raw.still.as_ref().is_none_or(|s| **s),
        approach: raw.approach.as_ref().is_some_and(|a| **a),
    }
}

pub(crate) fn robot(raw: &RawRobot) -> RobotCondition {
    RobotCondition {
        has: texts(raw.has.as_ref()),
        at: raw.at.as_ref().map(|a| a.to_string()),
        within_m: raw.within_m.as_ref().map_or(DEFAULT_WITHIN_M, |w| **w),
        arrived: raw.arrived.as_ref().is_some_and(|a| **a),
        holds: raw.holds.as_ref().is_some_and(|h| **h),
    }
}

/// One of `allowed`, or the message saying what is.
pub(crate) fn one_of(word: &S, what: &str, allowed: &[&str]) -> Result<(), String> {
    if allowed.contains(&word.as_str()) {
        Ok(())
    } else {
        Err(format!(
            "unknown {what} `{}`; use one of: {}",
            word.as_str(),
            allowed.join(", ")
        ))
    }
}

impl super::Check<'_> {
    /// `who:` and `robot:` of an action: kinds among `by`, known states,
    /// postures, rooms, equipment and places; `who:` only on a person's action.
    pub(super) fn conditions(
        &mut self,
        raw: &super::RawAction,
        known: &super::Known<'_>,
        by_robot: bool,
    ) {
        let by: Vec<&str> = raw.by.0.iter().map(|w| w.as_str()).collect();
        for entry in raw.who.iter().flatten() {
            if by_robot {
                self.invalid(
                    &raw.name,
                    format!(
                        "action `{}` is a robot's: `who` says which people may take a person's action; use `robot` for the robot",
                        raw.name.as_str()
                    ),
                );
                break;
            }
            for kind in &entry.kind.0 {
                if !by.contains(&kind.as_str()) {
                    self.invalid(
                        kind,
                        format!(
                            "`who` names `{}`, which `by` does not list ({}); add it to `by`",
                            kind.as_str(),
                            by.join(", ")
                        ),
                    );
                }
            }
            let lists = [
                (entry.status.as_ref(), "clinical state", STATUSES),
                (entry.posture.as_ref(), "posture", POSTURES),
            ];
            for (words, what, allowed) in lists {
                for word in words.iter().flat_map(|w| w.0.iter()) {
                    if let Err(message) = one_of(word, what, allowed) {
                        self.invalid(word, message);
                    }
                }
            }
            if let Some(room) = &entry.in_room
                && !known.rooms.contains_key(room.as_str())
            {
                let rooms: Vec<&str> = known.rooms.keys().map(String::as_str).collect();
                self.invalid(
                    room,
                    format!(
                        "unknown room `{}`; rooms of the map: {}",
                        room.as_str(),
                        if rooms.is_empty() {
                            "none".to_string()
                        } else {
                            rooms.join(", ")
                        }
                    ),
                );
            }
        }
        let Some(robot) = &raw.robot else {
            return;
        };
        for word in robot.has.iter().flat_map(|w| w.0.iter()) {
            if let Err(message) = one_of(word, "equipment", EQUIPMENT) {
                self.invalid(word, message);
            }
        }
        if let Some(at) = &robot.at
            && !known.places.contains_key(at.as_str())
        {
            self.errors.push(
                self.file.at(at),
                crate::error::ErrorKind::UnknownPlace {
                    place: at.to_string(),
                    known: crate::load::join(known.places.keys()),
                },
            );
        }
        if let Some(w) = &robot.within_m
            && !(w.is_finite() && **w > 0.0)
        {
            self.errors.push(
                self.file.at(w),
                crate::error::ErrorKind::Invalid {
                    message: format!("`within_m` {} is not a distance; give metres above 0", **w),
                },
            );
        }
        if let Some(flag) = &robot.arrived
            && **flag
            && robot.at.is_none()
        {
            self.errors.push(
                self.file.at(flag),
                crate::error::ErrorKind::Invalid {
                    message: "`robot: { arrived: true }` needs `at: <place>`: where it must have driven to".into(),
                },
            );
        }
    }
}
