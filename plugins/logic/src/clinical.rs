//! The clinical record in the knowledge base: key `<patient>.mobility`.

/// How well a patient can move, from the clinical record.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mobility {
    /// Can take the meal from the tray unaided (`self-sufficient`).
    SelfSufficient,
    /// Cannot take the meal but is not bedridden (`needs-help`).
    NeedsHelp,
    /// Confined to bed (`bedridden`).
    Bedridden,
}

impl Mobility {
    /// Parses a knowledge-base value.
    pub fn parse(value: &str) -> Result<Self, String> {
        match value {
            "self-sufficient" => Ok(Self::SelfSufficient),
            "needs-help" => Ok(Self::NeedsHelp),
            "bedridden" => Ok(Self::Bedridden),
            other => Err(format!(
                "unknown mobility `{other}` (expected self-sufficient, needs-help or bedridden)"
            )),
        }
    }

    /// The knowledge-base value.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::SelfSufficient => "self-sufficient",
            Self::NeedsHelp => "needs-help",
            Self::Bedridden => "bedridden",
        }
    }

    /// Whether the patient can take the meal without help.
    pub fn can_self_care(self) -> bool {
        self == Self::SelfSufficient
    }
}

/// The knowledge-base key of a patient's mobility.
pub fn mobility_key(patient: &str) -> String {
    format!("{patient}.mobility")
}

/// Reads the patient's mobility from a knowledge-base lookup: an error
/// naming the key when there is no record or its value is unknown.
pub fn mobility(
    knowledge: impl FnOnce(&str) -> Option<String>,
    patient: &str,
) -> Result<Mobility, String> {
    let key = mobility_key(patient);
    let value = knowledge(&key)
        .ok_or_else(|| format!("the knowledge base has no clinical record `{key}`"))?;
    Mobility::parse(&value).map_err(|e| format!("`{key}`: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_every_value_and_rejects_others() {
        assert_eq!(Mobility::parse("bedridden"), Ok(Mobility::Bedridden));
        assert_eq!(Mobility::parse("needs-help"), Ok(Mobility::NeedsHelp));
        assert!(
            Mobility::parse("self-sufficient")
                .expect("valid")
                .can_self_care()
        );
        assert!(Mobility::parse("Bedridden").is_err());
    }
}
