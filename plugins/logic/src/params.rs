//! Looking up named parameters.

use crate::env::Param;

/// The value of the required parameter `name`, or an error naming it and the
/// parameters that were given.
pub fn required<'a>(params: &'a [Param], name: &str) -> Result<&'a str, String> {
    optional(params, name).ok_or_else(|| {
        let given: Vec<&str> = params.iter().map(|(n, _)| n.as_str()).collect();
        format!(
            "missing parameter `{name}` (given: {})",
            if given.is_empty() {
                "none".to_string()
            } else {
                given.join(", ")
            }
        )
    })
}

/// The value of the parameter `name`, if given.
pub fn optional<'a>(params: &'a [Param], name: &str) -> Option<&'a str> {
    params
        .iter()
        .find(|(n, _)| n == name)
        .map(|(_, v)| v.as_str())
}

/// The parameter `name` as a number of seconds (finite, not negative), or
/// `default` when it is not given; an error naming the parameter and the value
/// when it is not such a number.
pub fn seconds(params: &[Param], name: &str, default: f64) -> Result<f64, String> {
    match optional(params, name) {
        None => Ok(default),
        Some(text) => match text.trim().parse::<f64>() {
            Ok(s) if s.is_finite() && s >= 0.0 => Ok(s),
            _ => Err(format!(
                "`{name}` is not a number of seconds (0 or more): `{text}`"
            )),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(n: &str, v: &str) -> Param {
        (n.to_string(), v.to_string())
    }

    #[test]
    fn finds_a_given_parameter() {
        let params = [p("patient", "inpatient"), p("room", "patient_room")];
        assert_eq!(required(&params, "room"), Ok("patient_room"));
    }

    #[test]
    fn missing_parameter_names_it_and_the_given_ones() {
        let params = [p("patient", "inpatient")];
        let err = required(&params, "room").expect_err("room is missing");
        assert_eq!(err, "missing parameter `room` (given: patient)");
        assert_eq!(
            required(&[], "room").expect_err("nothing given"),
            "missing parameter `room` (given: none)"
        );
    }

    #[test]
    fn seconds_default_value_and_errors() {
        assert_eq!(seconds(&[], "timeout_s", 600.0), Ok(600.0));
        assert_eq!(
            seconds(&[p("timeout_s", "2.5")], "timeout_s", 600.0),
            Ok(2.5)
        );
        for bad in ["soon", "-1", "inf", "NaN", ""] {
            let err = seconds(&[p("timeout_s", bad)], "timeout_s", 1.0).expect_err(bad);
            assert!(err.contains("`timeout_s`") && err.contains(bad), "{err}");
        }
    }
}
