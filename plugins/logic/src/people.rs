//! The kinds of people the simulation perceives (its `HumanKind` names).

/// Every kind of person, as perception names them.
pub const KINDS: [&str; 11] = [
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

/// Whether `name` is one of [`KINDS`].
pub fn is_kind(name: &str) -> bool {
    KINDS.contains(&name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knows_the_simulation_kinds_only() {
        assert!(is_kind("nurse") && is_kind("healthcare_operator"));
        assert!(!is_kind("nurse_1") && !is_kind("Nurse") && !is_kind(""));
    }
}
