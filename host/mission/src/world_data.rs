//! The data-driven world of `map.yaml`: the objects of the mission (each
//! with a state and a holder, shared or one per robot) and the actions robots
//! and people take on them. The simulation (`adaptask-sim`) carries them out;
//! here they are parsed and checked, every error located at `file:line:col`.
//!
//! ```yaml
//! objects:
//!   locked_drawer: { state: closed, per_robot: true }
//!   sample:        { state: with-nurse, holder: nurse }
//! actions:
//!   - { name: open, object: locked_drawer, by: robot, from: [closed], to: open, duration_s: 2 }
//!   - name: deposit
//!     object: sample
//!     by: nurse
//!     from: [with-nurse]
//!     to: in-drawer
//!     near: robot
//!     requires: { locked_drawer: open }
//!     holder: robot
//!     duration_s: 8
//!     event: sample-deposited
//! ```

use std::collections::{BTreeMap, BTreeSet};

use marked_yaml::Spanned;
use serde::{Deserialize, Serialize};

use crate::convert::is_kebab_case;
use crate::error::ErrorKind;
use crate::load::{Errors, SourceFile, join};
use crate::map::{Map, Place, Room};
use crate::model::Loc;
use crate::raw::{Key, S};

mod conditions;

pub use conditions::{
    DEFAULT_WITHIN_M, EQUIPMENT, POSTURES, PersonCondition, RobotCondition, STATUSES,
};
use conditions::{RawDuration, RawPerson, RawRobot, Words};

/// The actor of an action taken by a robot (`by: robot`).
pub const ROBOT: &str = "robot";

/// The kinds of people an action may be `by` (the simulation's person kinds).
pub const PERSON_KINDS: &[&str] = &[
    "inpatient",
    "visitor",
    "nurse",
    "kitchen_assistant",
    "technician",
    "resident",
    "caregiver",
    "receptionist",
    "entrance_manager",
    "healthcare_operator",
    "pharmacist",
];

/// Longest object, state, action or event name, in bytes: the capacity of a
/// name in the simulation's world state.
pub const NAME_LIMIT: usize = 31;

/// An object of `map.yaml`'s `objects:`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MapObject {
    /// The state it starts in (`closed`, `with-nurse`).
    pub state: String,
    /// Who or what holds it at the start: a place, a person id or a robot id
    /// (people and robots come from the scenario, so they are checked when the
    /// simulation is built); `None` when nothing holds it, and always for a
    /// per-robot object (each instance is held by its robot).
    pub holder: Option<String>,
    /// `true`: every robot has its own instance (its equipment, e.g. a drawer).
    pub per_robot: bool,
    /// States it may be put in beyond its start state and the actions' `to`
    /// states (e.g. by a scenario), so that actions may name them in `from`
    /// and `requires`.
    pub states: Vec<String>,
}

/// Where the actor of an action must be (within the simulation's reach).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub enum Near {
    /// `near: robot`: by a robot standing still (another robot, for a
    /// robot's action), which is then the robot at hand.
    Robot,
    /// `near: holder`: by the object's holder (robot, person or place).
    Holder,
    /// `near: <place>`: by that place of the map.
    Place(String),
}

/// Who holds the object after an action.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub enum NewHolder {
    /// `holder: robot`: the robot at hand.
    Robot,
    /// `holder: actor`: the robot or person who acted.
    Actor,
    /// `holder: <place>`: that place of the map.
    Place(String),
    /// `holder: none`: nothing holds it.
    Nobody,
}

/// An action of `map.yaml`'s `actions:`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct MapAction {
    /// The verb (`open`); a robot skill passes it to `act(action, object)`.
    pub name: String,
    /// The object acted on (a key of `objects:`).
    pub object: String,
    /// `robot`, or the kinds of person who do it by themselves (a list is
    /// kept joined by `, `, as [`MapAction::kinds`] reads it).
    pub by: String,
    /// States the object must be in (empty: any).
    pub from: Vec<String>,
    /// The state afterwards (`None`: unchanged; always given for a person's action).
    pub to: Option<String>,
    /// How long it takes, simulated seconds (the shortest, when drawn).
    pub duration_s: f64,
    /// The longest duration when it is drawn from the world's seeded
    /// generator (`duration_s: [min, max]`), seconds.
    pub duration_max_s: Option<f64>,
    /// How close the actor must be to what `near` names, metres (`None`:
    /// the simulation's default reach).
    pub reach_m: Option<f64>,
    /// Who may take a person's action, in order of preference (empty: any
    /// person of a `by` kind who stands still).
    pub who: Vec<PersonCondition>,
    /// What the robot must be or have: the acting robot of a robot's
    /// action, the robot at hand of a person's.
    pub robot: Option<RobotCondition>,
    /// Where the actor must be (`None`: no distance condition).
    pub near: Option<Near>,
    /// Other objects' states the action needs (a per-robot object: the
    /// instance of the robot at hand).
    pub requires: BTreeMap<String, String>,
    /// Who holds the object afterwards (`None`: unchanged).
    pub holder: Option<NewHolder>,
    /// The world event it reports when done (kebab-case), if any.
    pub event: Option<String>,
}

impl MapAction {
    /// Whether a robot takes it (on the command `act`), rather than a person by themselves.
    pub fn by_robot(&self) -> bool {
        self.by == ROBOT
    }

    /// The kinds of person `by` names (none for a robot's action).
    pub fn kinds(&self) -> impl Iterator<Item = &str> {
        self.by.split(", ").filter(|k| !k.is_empty() && *k != ROBOT)
    }
}

impl Map {
    /// The object named `name`.
    pub fn object(&self, name: &str) -> Option<&MapObject> {
        self.objects.get(name)
    }

    /// The action named `name` on `object`.
    pub fn action(&self, name: &str, object: &str) -> Option<&MapAction> {
        self.actions
            .iter()
            .find(|a| a.name == name && a.object == object)
    }

    /// Every state object `name` can be in by the map: its start state, its
    /// `states:` and the `to` of every action on it.
    pub fn object_states(&self, name: &str) -> BTreeSet<&str> {
        let mut states: BTreeSet<&str> = BTreeSet::new();
        if let Some(object) = self.objects.get(name) {
            states.insert(&object.state);
            states.extend(object.states.iter().map(String::as_str));
        }
        states.extend(
            self.actions
                .iter()
                .filter(|a| a.object == name)
                .filter_map(|a| a.to.as_deref()),
        );
        states
    }
}

/// An entry of `objects:` as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawObject {
    pub state: S,
    pub holder: Option<S>,
    pub per_robot: Option<Spanned<bool>>,
    pub states: Option<Vec<S>>,
}

/// An entry of `actions:` as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawAction {
    pub name: S,
    pub object: S,
    pub by: Words,
    pub who: Option<Vec<RawPerson>>,
    pub robot: Option<RawRobot>,
    pub from: Option<Vec<S>>,
    pub to: Option<S>,
    pub duration_s: Option<RawDuration>,
    pub near: Option<S>,
    pub reach_m: Option<Spanned<f64>>,
    pub requires: Option<BTreeMap<Key, S>>,
    pub holder: Option<S>,
    pub event: Option<S>,
}

/// What a state name is, for error messages.
const WORD: &str = "use lowercase letters and digits in words joined by single `-` or `_`, starting with a letter (e.g. `in-drawer`, `arm_free`)";
/// What a snake_case name is, for error messages.
const SNAKE_CASE: &str = "use lowercase letters, digits and single underscores, starting with a letter (e.g. `locked_drawer`)";

/// `locked_drawer`: lowercase letters and digits in words joined by single underscores.
fn is_snake_case(name: &str) -> bool {
    is_kebab_case(&name.replace('_', "-")) && !name.contains('-')
}

/// `in-drawer`, `arm_free`: a snake_case or kebab-case word.
fn is_word(name: &str) -> bool {
    is_kebab_case(&name.replace('_', "-"))
}

/// The map's data layer, converted and checked.
pub(crate) struct WorldData {
    pub objects: BTreeMap<String, MapObject>,
    pub actions: Vec<MapAction>,
}

/// Converts and checks `objects:` and `actions:` against the map's places
/// and events, pushing every problem found.
pub(crate) fn convert(
    objects: Option<BTreeMap<Key, RawObject>>,
    actions: Option<Vec<RawAction>>,
    places: &BTreeMap<String, Place>,
    rooms: &BTreeMap<String, Room>,
    events: &[String],
    file: &SourceFile,
    errors: &mut Errors,
) -> WorldData {
    let mut check = Check { file, errors };
    let objects: BTreeMap<String, MapObject> = objects
        .unwrap_or_default()
        .into_iter()
        .map(|(key, raw)| {
            let name = key.0;
            check.object(&name, &raw);
            (name.to_string(), object(raw))
        })
        .collect();
    let raw_actions = actions.unwrap_or_default();
    // The states each object can reach, for `from` and `requires`.
    let mut states: BTreeMap<&str, BTreeSet<&str>> = objects
        .iter()
        .map(|(name, o)| {
            let mut set: BTreeSet<&str> = o.states.iter().map(String::as_str).collect();
            set.insert(&o.state);
            (name.as_str(), set)
        })
        .collect();
    for raw in &raw_actions {
        if let (Some(set), Some(to)) = (states.get_mut(raw.object.as_str()), &raw.to) {
            set.insert(to.as_str());
        }
    }
    let known = Known {
        objects: &objects,
        states: &states,
        places,
        rooms,
        events,
    };
    let mut first: BTreeMap<(&str, &str), Loc> = BTreeMap::new();
    for raw in &raw_actions {
        let pair = (raw.name.as_str(), raw.object.as_str());
        if let Some(at) = first.get(&pair) {
            check.invalid(
                &raw.name,
                format!(
                    "action `{}` on `{}` is declared twice (first at {at}); an action is one (name, object) pair, remove or rename one",
                    pair.0, pair.1
                ),
            );
        } else {
            first.insert(pair, file.at(&raw.name));
        }
        check.action(raw, &known);
    }
    let actions = raw_actions.iter().map(action).collect();
    WorldData { objects, actions }
}

fn object(raw: RawObject) -> MapObject {
    MapObject {
        state: raw.state.to_string(),
        holder: raw.holder.map(|h| h.to_string()),
        per_robot: raw.per_robot.is_some_and(|p| *p),
        states: raw
            .states
            .unwrap_or_default()
            .iter()
            .map(|s| s.to_string())
            .collect(),
    }
}

fn action(raw: &RawAction) -> MapAction {
    MapAction {
        name: raw.name.to_string(),
        object: raw.object.to_string(),
        by: raw.by.joined(),
        from: raw.from.iter().flatten().map(|s| s.to_string()).collect(),
        to: raw.to.as_ref().map(|s| s.to_string()),
        duration_s: raw.duration_s.as_ref().map_or(0.0, |d| d.min),
        duration_max_s: raw.duration_s.as_ref().and_then(|d| d.max),
        reach_m: raw.reach_m.as_ref().map(|r| **r),
        who: raw.who.iter().flatten().map(conditions::person).collect(),
        robot: raw.robot.as_ref().map(conditions::robot),
        near: raw.near.as_ref().map(|n| match n.as_str() {
            "robot" => Near::Robot,
            "holder" => Near::Holder,
            place => Near::Place(place.to_string()),
        }),
        requires: raw
            .requires
            .iter()
            .flatten()
            .map(|(k, v)| (k.0.to_string(), v.to_string()))
            .collect(),
        holder: raw.holder.as_ref().map(|h| match h.as_str() {
            "robot" => NewHolder::Robot,
            "actor" => NewHolder::Actor,
            "none" => NewHolder::Nobody,
            place => NewHolder::Place(place.to_string()),
        }),
        event: raw.event.as_ref().map(|e| e.to_string()),
    }
}

/// What an action's names are checked against.
struct Known<'a> {
    objects: &'a BTreeMap<String, MapObject>,
    states: &'a BTreeMap<&'a str, BTreeSet<&'a str>>,
    places: &'a BTreeMap<String, Place>,
    rooms: &'a BTreeMap<String, Room>,
    events: &'a [String],
}

struct Check<'a> {
    file: &'a SourceFile,
    errors: &'a mut Errors,
}

impl Check<'_> {
    fn invalid(&mut self, at: &S, message: String) {
        self.errors
            .push(self.file.at(at), ErrorKind::Invalid { message });
    }

    /// A name that must fit the simulation's world state.
    fn fits(&mut self, name: &S, what: &str) {
        if name.len() > NAME_LIMIT {
            self.invalid(
                name,
                format!(
                    "{what} `{}` is {} bytes long; the simulation carries names of at most {NAME_LIMIT} bytes, shorten it",
                    name.as_str(),
                    name.len()
                ),
            );
        }
    }

    /// A state name: a word that fits.
    fn state(&mut self, state: &S, what: &str) {
        if is_word(state) {
            self.fits(state, what);
        } else {
            self.invalid(
                state,
                format!("{what} `{}` is not a state name; {WORD}", state.as_str()),
            );
        }
    }

    fn object(&mut self, name: &S, raw: &RawObject) {
        if !is_snake_case(name) {
            self.invalid(
                name,
                format!(
                    "object name `{}` is not snake_case; {SNAKE_CASE}",
                    name.as_str()
                ),
            );
        } else {
            self.fits(name, "object name");
        }
        self.state(&raw.state, "state");
        for state in raw.states.iter().flatten() {
            self.state(state, "state");
        }
        if let Some(holder) = &raw.holder {
            if raw.per_robot.as_ref().is_some_and(|p| **p) {
                self.invalid(
                    holder,
                    format!(
                        "object `{}` is per_robot: each robot holds its own instance, so it has no `holder`; remove it",
                        name.as_str()
                    ),
                );
            } else if holder.is_empty() {
                self.invalid(
                    holder,
                    "an empty `holder`; name a place, a person or a robot, or remove it".into(),
                );
            } else {
                self.fits(holder, "holder");
            }
        }
    }

    fn action(&mut self, raw: &RawAction, known: &Known<'_>) {
        if is_snake_case(&raw.name) {
            self.fits(&raw.name, "action name");
        } else {
            self.invalid(
                &raw.name,
                format!(
                    "action name `{}` is not snake_case; {SNAKE_CASE}",
                    raw.name.as_str()
                ),
            );
        }
        let by_robot = self.by(raw);
        if let Some(d) = &raw.duration_s {
            let bad = |x: f64| !(x.is_finite() && x >= 0.0);
            let message = if bad(d.min) || d.max.is_some_and(bad) {
                Some(format!(
                    "`duration_s` {} is not a duration; give 0 or more seconds, or `[min, max]` seconds to draw from",
                    d.max
                        .map_or(d.min.to_string(), |m| format!("[{}, {m}]", d.min))
                ))
            } else {
                d.max.filter(|&m| m < d.min).map(|m| {
                    format!(
                        "`duration_s: [{}, {m}]`: the longest is shorter than the shortest; write `[{m}, {}]`",
                        d.min, d.min
                    )
                })
            };
            if let Some(message) = message {
                self.errors
                    .push(self.file.span(&d.span), ErrorKind::Invalid { message });
            }
        }
        if let Some(r) = &raw.reach_m
            && !(r.is_finite() && **r > 0.0)
        {
            self.errors.push(
                self.file.at(r),
                ErrorKind::Invalid {
                    message: format!("`reach_m` {} is not a distance; give metres above 0", **r),
                },
            );
        }
        self.conditions(raw, known, by_robot);
        for state in raw.from.iter().flatten() {
            self.state(state, "state");
        }
        if let Some(to) = &raw.to {
            self.state(to, "state");
        }
        self.event(raw, known.events);
        self.places(raw, known.places);
        let Some(object) = known.objects.get(raw.object.as_str()) else {
            self.invalid(
                &raw.object,
                format!(
                    "action `{}` names unknown object `{}`; declare it under `objects:` or use one of: {}",
                    raw.name.as_str(),
                    raw.object.as_str(),
                    join(known.objects.keys())
                ),
            );
            return;
        };
        if object.per_robot
            && let Some(holder) = &raw.holder
        {
            self.invalid(
                holder,
                format!(
                    "object `{}` is per_robot and stays with its robot: an action cannot change its holder; remove `holder`",
                    raw.object.as_str()
                ),
            );
        }
        let states = &known.states[raw.object.as_str()];
        for state in raw.from.iter().flatten() {
            self.reachable(state, raw.object.as_str(), states);
        }
        for (key, state) in raw.requires.iter().flatten() {
            match known.states.get(key.0.as_str()) {
                Some(states) => self.reachable(state, key.0.as_str(), states),
                None => self.invalid(
                    &key.0,
                    format!(
                        "`requires` names unknown object `{}`; use one of: {}",
                        key.0.as_str(),
                        join(known.objects.keys())
                    ),
                ),
            }
        }
        if !by_robot {
            self.person_action(raw);
        }
    }

    /// `by`: `robot` alone, or kinds of person. Returns whether it is `robot`.
    fn by(&mut self, raw: &RawAction) -> bool {
        let words = &raw.by.0;
        if words.iter().any(|w| w.as_str() == ROBOT) {
            if words.len() > 1 {
                self.invalid(
                    &words[0],
                    "`by` lists `robot` with other actors; a robot's action is `by: robot` alone"
                        .into(),
                );
            }
            return true;
        }
        if words.is_empty() {
            self.invalid(
                &raw.name,
                format!(
                    "action `{}` has an empty `by`; name `robot` or kinds of person",
                    raw.name.as_str()
                ),
            );
        }
        for kind in words {
            if !PERSON_KINDS.contains(&kind.as_str()) {
                self.invalid(
                    kind,
                    format!(
                        "`by: {}` is neither `robot` nor a kind of person ({})",
                        kind.as_str(),
                        PERSON_KINDS.join(", ")
                    ),
                );
            }
        }
        false
    }

    /// A person's action happens by itself whenever it is enabled, so it must
    /// disable itself: a `to` outside its `from`.
    fn person_action(&mut self, raw: &RawAction) {
        let from: Vec<&str> = raw.from.iter().flatten().map(|s| s.as_str()).collect();
        match &raw.to {
            None => self.invalid(
                &raw.name,
                format!(
                    "action `{}` is taken by a {} by themselves whenever it is enabled: give it a `to` state (and `from` states without it) so that it happens once",
                    raw.name.as_str(),
                    raw.by.joined()
                ),
            ),
            Some(to) if from.is_empty() || from.contains(&to.as_str()) => self.invalid(
                to,
                format!(
                    "action `{}` is taken by a {} by themselves whenever it is enabled, and after it the object would be in a state it starts from again; list `from` states that do not include `{}`",
                    raw.name.as_str(),
                    raw.by.joined(),
                    to.as_str()
                ),
            ),
            Some(_) => {}
        }
    }

    /// A `from` or `requires` state must be one the object can be in.
    fn reachable(&mut self, state: &S, object: &str, states: &BTreeSet<&str>) {
        if is_word(state) && !states.contains(state.as_str()) {
            self.invalid(
                state,
                format!(
                    "object `{object}` is never in state `{}`: its states are {} (its start state, its `states:` and the actions' `to`); fix the name, or list it under the object's `states:` when a scenario sets it",
                    state.as_str(),
                    states.iter().copied().collect::<Vec<_>>().join(", ")
                ),
            );
        }
    }

    fn event(&mut self, raw: &RawAction, events: &[String]) {
        let Some(event) = &raw.event else {
            return;
        };
        if !is_kebab_case(event) {
            self.invalid(
                event,
                format!(
                    "event `{}` is not a kebab-case name; use lowercase letters, digits and single hyphens, starting with a letter (e.g. `sample-deposited`)",
                    event.as_str()
                ),
            );
        } else if !events.is_empty() && !events.iter().any(|e| e == event.as_str()) {
            self.errors.push(
                self.file.at(event),
                ErrorKind::UnknownEvent {
                    event: event.to_string(),
                    known: events.join(", "),
                },
            );
        } else {
            self.fits(event, "event");
        }
    }

    /// `near` and `holder` name a keyword or a place of the map.
    fn places(&mut self, raw: &RawAction, places: &BTreeMap<String, Place>) {
        let near = raw
            .near
            .as_ref()
            .filter(|n| !matches!(n.as_str(), "robot" | "holder"));
        let holder = raw
            .holder
            .as_ref()
            .filter(|h| !matches!(h.as_str(), "robot" | "actor" | "none"));
        for (place, keywords) in [
            (near, "`robot`, `holder`"),
            (holder, "`robot`, `actor`, `none`"),
        ] {
            if let Some(place) = place
                && !places.contains_key(place.as_str())
            {
                self.errors.push(
                    self.file.at(place),
                    ErrorKind::UnknownPlace {
                        place: place.to_string(),
                        known: format!("{keywords}, {}", join(places.keys())),
                    },
                );
            }
        }
    }
}
