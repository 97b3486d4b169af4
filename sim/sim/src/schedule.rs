//! People's timed moves (`schedule:` in a scenario's person): entering the
//! world, walking to a place or point, leaving. Parsed and checked here with
//! located errors; [`crate::people`] carries them out.

use std::path::Path;

use adaptask_mission::map::Map;
use adaptask_mission::model::Loc;
use marked_yaml::Spanned;
use serde::Deserialize;

use crate::error::SimError;
use crate::scenario::Point;
use crate::world::HumanSpec;

/// Where a scheduled walk goes: a place of the map (`go_to: kitchen`) or a
/// point (`go_to: { x: 1.0, y: 7.5 }`).
#[derive(Debug, Clone, PartialEq)]
pub enum TargetSpec {
    /// A place of `map.yaml`.
    Place(String),
    /// Coordinates, metres.
    Point(Point),
}

impl<'de> Deserialize<'de> for TargetSpec {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Target;
        impl<'de> serde::de::Visitor<'de> for Target {
            type Value = TargetSpec;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a place name or a point `{ x, y }`")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<TargetSpec, E> {
                Ok(TargetSpec::Place(v.to_string()))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                map: A,
            ) -> Result<TargetSpec, A::Error> {
                Point::deserialize(serde::de::value::MapAccessDeserializer::new(map))
                    .map(TargetSpec::Point)
            }
        }
        deserializer.deserialize_any(Target)
    }
}

/// One entry of a person's `schedule:` as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MoveSpec {
    /// Simulated time at which the move starts, seconds (or later, when the
    /// move before it is still going on).
    pub at_s: f64,
    /// `true`: the person is absent until `at_s`, then appears at their
    /// `position` / `place`. Only as the first entry.
    #[serde(default)]
    pub enter: Option<bool>,
    /// Walk to this place or point and stay.
    #[serde(default)]
    pub go_to: Option<TargetSpec>,
    /// Walk to this place or point and leave the world there.
    #[serde(default)]
    pub leave: Option<TargetSpec>,
}

/// What a scheduled move does.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MoveAction {
    /// Appear at the person's start position (absent before).
    Enter,
    /// Walk to (x, y) and stay there.
    GoTo {
        /// x, metres.
        x: f64,
        /// y, metres.
        y: f64,
    },
    /// Walk to (x, y) and leave the world (no longer seen, no obstacle).
    Leave {
        /// x, metres.
        x: f64,
        /// y, metres.
        y: f64,
    },
}

/// A timed move of a person, with coordinates resolved against the map.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScheduledMove {
    /// Earliest start, simulated seconds.
    pub at_s: f64,
    /// What happens.
    pub action: MoveAction,
}

/// Whether a schedule starts with the person absent (its first move is `Enter`).
pub fn enters_later(schedule: &[ScheduledMove]) -> bool {
    schedule
        .first()
        .is_some_and(|m| m.action == MoveAction::Enter)
}

fn loc_of(path: &Path, entry: &Spanned<MoveSpec>) -> Loc {
    let marker = entry.span().start();
    Loc {
        file: path.display().to_string().into(),
        line: marker.map_or(0, |m| m.line()),
        col: marker.map_or(0, |m| m.column()),
    }
}

/// Checks a person's schedule and resolves its places and points against
/// the map: times finite, non-negative and in order; exactly one of `enter`
/// / `go_to` / `leave` per entry; `enter: true` only first; nothing after a
/// `leave`; known places; points inside a room of the map (when it has
/// rooms). Errors are located at the entry.
pub(crate) fn resolve(
    path: &Path,
    person: &str,
    entries: &[Spanned<MoveSpec>],
    map: &Map,
) -> Result<Vec<ScheduledMove>, SimError> {
    let mut out: Vec<ScheduledMove> = Vec::with_capacity(entries.len());
    for (i, entry) in entries.iter().enumerate() {
        let located = |message: String| SimError::Located {
            loc: loc_of(path, entry),
            message: format!("person `{person}`, schedule entry {}: {message}", i + 1),
        };
        if !entry.at_s.is_finite() || entry.at_s < 0.0 {
            return Err(located(format!(
                "`at_s` must be a time of 0 s or more, not {}",
                entry.at_s
            )));
        }
        if let Some(before) = out.last() {
            if entry.at_s < before.at_s {
                return Err(located(format!(
                    "`at_s` {} is earlier than the entry before it ({} s): entries go in time order",
                    entry.at_s, before.at_s
                )));
            }
            if matches!(before.action, MoveAction::Leave { .. }) {
                return Err(located(
                    "nothing can follow a `leave`: the person has left".into(),
                ));
            }
        }
        let target = |t: &TargetSpec| -> Result<(f64, f64), SimError> {
            let (x, y) = match t {
                TargetSpec::Place(name) => {
                    let p = map
                        .places
                        .get(name)
                        .ok_or_else(|| located(format!("unknown place `{name}`")))?;
                    (p.x, p.y)
                }
                TargetSpec::Point(p) => (p.x, p.y),
            };
            if !(x.is_finite() && y.is_finite()) {
                return Err(located("a coordinate is not a finite number".into()));
            }
            if !map.rooms.is_empty() && !map.rooms.values().any(|r| r.contains(x, y)) {
                return Err(located(format!(
                    "({x:.2}, {y:.2}) lies outside every room of the map"
                )));
            }
            Ok((x, y))
        };
        let action = match (&entry.enter, &entry.go_to, &entry.leave) {
            (Some(true), None, None) if i == 0 => MoveAction::Enter,
            (Some(true), None, None) => {
                return Err(located(
                    "`enter: true` can only be the first entry (the person is absent until then)"
                        .into(),
                ));
            }
            (Some(false), None, None) => {
                return Err(located(
                    "`enter: false` means nothing; leave the entry out".into(),
                ));
            }
            (None, Some(t), None) => {
                let (x, y) = target(t)?;
                MoveAction::GoTo { x, y }
            }
            (None, None, Some(t)) => {
                let (x, y) = target(t)?;
                MoveAction::Leave { x, y }
            }
            _ => {
                return Err(located(
                    "give exactly one of `enter: true`, `go_to` and `leave`".into(),
                ));
            }
        };
        out.push(ScheduledMove {
            at_s: entry.at_s,
            action,
        });
    }
    Ok(out)
}

/// The people once every scheduled move has been made: who has left is
/// gone, who enters is there, and who walks stands at the walk's target
/// (the simulation stops them at the nearest free spot, within 0.55 m). This
/// is the world of a decision taken after the last scheduled move ends.
pub fn settled_humans(humans: &[HumanSpec]) -> Vec<HumanSpec> {
    humans
        .iter()
        .filter_map(|h| {
            let mut settled = HumanSpec {
                schedule: Vec::new(),
                ..h.clone()
            };
            for m in &h.schedule {
                match m.action {
                    MoveAction::Enter => {}
                    MoveAction::GoTo { x, y } => (settled.x, settled.y) = (x, y),
                    MoveAction::Leave { .. } => return None,
                }
            }
            Some(settled)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use adaptask_sim_ipc::{HumanKind, HumanPosture, HumanStatus};

    fn person(id: &str, schedule: Vec<ScheduledMove>) -> HumanSpec {
        HumanSpec {
            id: id.into(),
            kind: HumanKind::Visitor,
            status: HumanStatus::NotApplicable,
            posture: HumanPosture::Standing,
            x: 0.0,
            y: 0.0,
            schedule,
        }
    }

    #[test]
    fn settled_people_have_left_entered_and_walked() {
        let at = |at_s, action| ScheduledMove { at_s, action };
        let humans = [
            person("stays", Vec::new()),
            person(
                "leaves",
                vec![at(1.0, MoveAction::Leave { x: 4.0, y: 3.0 })],
            ),
            person(
                "walks-in",
                vec![
                    at(2.0, MoveAction::Enter),
                    at(2.0, MoveAction::GoTo { x: 1.0, y: 7.5 }),
                ],
            ),
        ];
        let settled = settled_humans(&humans);
        let seen: Vec<(&str, f64, f64)> =
            settled.iter().map(|h| (h.id.as_str(), h.x, h.y)).collect();
        assert_eq!(seen, [("stays", 0.0, 0.0), ("walks-in", 1.0, 7.5)]);
        assert!(settled.iter().all(|h| h.schedule.is_empty()));
    }
}
