//! Simulation time in skills: timeouts of waits, and time stamps written to
//! the knowledge base.

use crate::env::{Param, SkillEnv};
use crate::params;

/// A wait's time limit: the parameter `timeout_s` (or a default), counted
/// from the start of the skill.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timeout {
    /// How long the wait may last, in seconds.
    pub seconds: f64,
    /// Simulation time after which the wait has failed.
    pub until: f64,
}

impl Timeout {
    /// From `timeout_s` (default `default_s`), starting now; an error naming
    /// the parameter when it is not a number of seconds.
    pub fn from_params(env: &dyn SkillEnv, p: &[Param], default_s: f64) -> Result<Self, String> {
        let seconds = params::seconds(p, "timeout_s", default_s)?;
        Ok(Self {
            seconds,
            until: env.now() + seconds,
        })
    }

    /// Whether the time limit has passed.
    pub fn expired(&self, env: &dyn SkillEnv) -> bool {
        env.now() > self.until
    }
}

/// A time as written to the knowledge base: seconds rounded to hundredths,
/// e.g. `12.35 s` (the simulation clock advances in 0.05 s steps).
pub fn stamp(t: f64) -> String {
    format!("{} s", (t * 100.0).round() / 100.0)
}

/// A number of seconds for a message, e.g. `600` or `2.5`.
pub fn secs(s: f64) -> String {
    format!("{s}")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skills::test_env::{Robot, params};

    #[test]
    fn timeout_counts_from_the_start() {
        let mut r = Robot {
            time: 10.0,
            ..Robot::default()
        };
        let t = Timeout::from_params(&r, &params(&[("timeout_s", "5")]), 600.0).expect("valid");
        assert_eq!((t.seconds, t.until), (5.0, 15.0));
        r.time = 15.0;
        assert!(!t.expired(&r));
        r.time = 15.05;
        assert!(t.expired(&r));
        let d = Timeout::from_params(&r, &[], 600.0).expect("default");
        assert_eq!(d.seconds, 600.0);
        let err = Timeout::from_params(&r, &params(&[("timeout_s", "later")]), 1.0)
            .expect_err("not a number");
        assert!(err.contains("timeout_s"), "{err}");
    }

    #[test]
    fn stamps_round_to_hundredths() {
        assert_eq!(stamp(12.350000000000001), "12.35 s");
        assert_eq!(stamp(3.0), "3 s");
        assert_eq!(stamp(0.0), "0 s");
        assert_eq!(secs(2.5), "2.5");
    }
}
