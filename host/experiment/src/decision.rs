//! The decision table (`<mission>/decision-table.yaml`): the expected
//! alternative of a case from its conditions, as data, never from the
//! trigger plugins' code.

use std::path::Path;

use serde::Deserialize;

use crate::error::ExperimentError;

/// The file name of the decision table in a mission folder.
pub const DECISION_TABLE: &str = "decision-table.yaml";

/// The inpatient's clinical state (the `<patient>.mobility` record).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Mobility {
    /// Eats alone.
    SelfSufficient,
    /// Needs help.
    NeedsHelp,
    /// Cannot leave the bed.
    Bedridden,
}

impl Mobility {
    /// Every state, in file order.
    pub const ALL: [Mobility; 3] = [Self::SelfSufficient, Self::NeedsHelp, Self::Bedridden];

    /// The scenario-file spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::SelfSufficient => "self-sufficient",
            Self::NeedsHelp => "needs-help",
            Self::Bedridden => "bedridden",
        }
    }

    /// Parses the scenario-file spelling.
    pub fn parse(text: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.as_str() == text)
    }
}

/// Whether someone (a visitor or a nurse) is in the patient's room.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Company {
    /// Nobody but the patient.
    Alone,
    /// A visitor or a nurse is in the room.
    Accompanied,
}

impl Company {
    /// The decision-table spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Alone => "alone",
            Self::Accompanied => "accompanied",
        }
    }
}

/// The conditions of a rule; an absent one always holds.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct When {
    /// The patient's clinical state.
    #[serde(default)]
    pub mobility: Option<Mobility>,
    /// Whether the patient is alone.
    #[serde(default)]
    pub company: Option<Company>,
}

/// A rule's expected alternative, or several in order of preference: the
/// first one the mission has loaded counts (`[bed_table_service,
/// assistant_places_meal]`: the bed table, or without it the assistant).
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum Expect {
    /// One alternative.
    One(String),
    /// Alternatives in order of preference.
    Preferred(Vec<String>),
}

impl Expect {
    /// The alternatives, preferred first.
    pub fn names(&self) -> &[String] {
        match self {
            Self::One(name) => std::slice::from_ref(name),
            Self::Preferred(names) => names,
        }
    }
}

/// One rule: conditions → alternative.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rule {
    /// The conditions (none: the rule always holds).
    #[serde(default)]
    pub when: When,
    /// The expected alternative.
    pub expect: Expect,
}

/// A mission's decision table.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DecisionTable {
    /// The adaptable task it decides.
    pub task: String,
    /// The person whose clinical state counts.
    pub patient: String,
    /// The room in which a visitor or nurse counts as company.
    pub room: String,
    /// The rules, first match wins.
    pub rules: Vec<Rule>,
}

impl DecisionTable {
    /// Reads `<mission_dir>/decision-table.yaml`.
    pub fn load(mission_dir: &Path) -> Result<Self, ExperimentError> {
        let path = mission_dir.join(DECISION_TABLE);
        let text = std::fs::read_to_string(&path).map_err(|e| ExperimentError::Io {
            path: path.clone(),
            reason: e.to_string(),
        })?;
        Self::parse(&path, &text)
    }

    /// Parses decision-table text (`origin` names it in errors).
    pub fn parse(origin: &Path, text: &str) -> Result<Self, ExperimentError> {
        let options = marked_yaml::LoaderOptions::default().error_on_duplicate_keys(true);
        let table: Self = marked_yaml::from_yaml_with_options(0, text, options).map_err(|err| {
            let message = match &err {
                marked_yaml::FromYamlError::ParseYaml(inner) => inner.to_string(),
                marked_yaml::FromYamlError::FromNode(inner) => match inner.start_mark() {
                    Some(mark) => format!("{}:{}: {inner}", mark.line(), mark.column()),
                    None => inner.to_string(),
                },
            };
            ExperimentError::Invalid {
                path: origin.to_path_buf(),
                reason: message,
            }
        })?;
        if table.rules.is_empty() {
            return Err(ExperimentError::Invalid {
                path: origin.to_path_buf(),
                reason: "the table has no rules".into(),
            });
        }
        if let Some(i) = table.rules.iter().position(|r| r.expect.names().is_empty()) {
            return Err(ExperimentError::Invalid {
                path: origin.to_path_buf(),
                reason: format!("rule {} expects no alternative", i + 1),
            });
        }
        Ok(table)
    }

    /// The expected alternative under these conditions when every
    /// alternative is loaded (`None`: no rule holds).
    pub fn expect(&self, mobility: Mobility, company: Company) -> Option<&str> {
        self.expect_among(mobility, company, &|_| true)
    }

    /// The expected alternative when the mission has only the alternatives
    /// `loaded` accepts: the first matching rule that names a loaded one,
    /// its first loaded one (`None`: no such rule).
    pub fn expect_among(
        &self,
        mobility: Mobility,
        company: Company,
        loaded: &dyn Fn(&str) -> bool,
    ) -> Option<&str> {
        self.rules
            .iter()
            .filter(|r| {
                r.when.mobility.is_none_or(|m| m == mobility)
                    && r.when.company.is_none_or(|c| c == company)
            })
            .find_map(|r| r.expect.names().iter().find(|n| loaded(n)))
            .map(String::as_str)
    }

    /// Every alternative a rule names, in file order, once each.
    pub fn alternatives(&self) -> Vec<&str> {
        let mut names: Vec<&str> = Vec::new();
        for name in self.rules.iter().flat_map(|r| r.expect.names()) {
            if !names.contains(&name.as_str()) {
                names.push(name);
            }
        }
        names
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_matching_rule_wins() {
        let text = "task: t\npatient: p\nroom: r\nrules:\n  - when: { mobility: bedridden, company: alone }\n    expect: a3\n  - when: { mobility: needs-help, company: alone }\n    expect: a2\n  - expect: a1\n";
        let table = DecisionTable::parse(Path::new("d.yaml"), text).expect("valid");
        assert_eq!(
            table.expect(Mobility::Bedridden, Company::Alone),
            Some("a3")
        );
        assert_eq!(
            table.expect(Mobility::NeedsHelp, Company::Alone),
            Some("a2")
        );
        assert_eq!(
            table.expect(Mobility::Bedridden, Company::Accompanied),
            Some("a1")
        );
        assert_eq!(
            table.expect(Mobility::SelfSufficient, Company::Alone),
            Some("a1")
        );
    }

    #[test]
    fn a_preference_list_falls_back_to_the_next_loaded_alternative() {
        let text = "task: t\npatient: p\nroom: r\nrules:\n  - when: { mobility: bedridden, company: alone }\n    expect: [a3, a2]\n  - expect: a1\n";
        let table = DecisionTable::parse(Path::new("d.yaml"), text).expect("valid");
        let (m, c) = (Mobility::Bedridden, Company::Alone);
        assert_eq!(table.expect(m, c), Some("a3"));
        assert_eq!(table.expect_among(m, c, &|n| n != "a3"), Some("a2"));
        assert_eq!(table.expect_among(m, c, &|n| n == "a1"), Some("a1"));
        assert_eq!(table.expect_among(m, c, &|_| false), None);
        assert_eq!(table.alternatives(), ["a3", "a2", "a1"]);
    }

    #[test]
    fn unknown_fields_are_located_errors() {
        let text = "task: t\npatient: p\nroom: r\nrules:\n  - expect: a1\n    colour: red\n";
        let err = DecisionTable::parse(Path::new("d.yaml"), text).expect_err("unknown");
        assert!(err.to_string().contains("colour"), "{err}");
    }
}
