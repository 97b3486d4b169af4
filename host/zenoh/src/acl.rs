//! The coordinator router's access control (item 4 of issue 16: only the
//! mission's participants get in, each as itself).
//!
//! [`mission_acl`] makes the `access_control` section of the router's
//! Zenoh configuration from the mission's participants: its robots, the
//! simulator and its operators, each a subject matched by its
//! certificate's common name. Everything else is denied, in both flows:
//! a client whose certificate names no participant can do nothing.
//!
//! For each participant `P` of mission `m`, on the router's link to it:
//!
//! | flow | messages | keys |
//! |---|---|---|
//! | ingress | put, liveliness token | `adaptask/m/P/**` (its own segment) |
//! | ingress | declare subscriber | its role's keys (below) |
//! | egress | put | the same keys |
//! | ingress | liveliness subscriber, liveliness query | `adaptask/m/*/alive` |
//! | egress | liveliness token | `adaptask/m/*/alive` |
//! | egress | declare subscriber | `adaptask/m/**` (who listens: a publisher's matching status) |
//!
//! Role keys: a robot `r` subscribes to `adaptask/m/*/to/r`,
//! `adaptask/m/simulator/world`, `…/simulator/events`, `adaptask/m/status`
//! and `…/coordinator/start`; the simulator to `adaptask/m/*/commands`, the
//! status and the start; an operator `o` to the status and the start (what
//! [`crate::MissionWatch`] follows). Robots and operators may look for the
//! mission by the coordinator's token (`adaptask/*/coordinator/alive`, a
//! liveliness query, as [`crate::presence::missions`] asks). An operator may query
//! `adaptask/m/o/control` (ingress query, egress reply; egress the
//! coordinator's queryable `adaptask/m/*/control`, see [`crate::control`]).
//!
//! The coordinator is the router's own session: access control filters
//! links, not the router's local session, so it needs no rule.

use serde_json::{Value, json};

use crate::error::ZenohError;
use crate::keys;

/// Names no robot or operator may take: they are segments of keys that
/// are not a participant's own (`adaptask/<m>/status`), the router's
/// session, the simulator, or the CA's files.
pub const RESERVED: [&str; 4] = [keys::COORDINATOR, keys::SIMULATOR, "status", "ca"];

/// The `access_control` section for `mission`'s router: its `robots` (by
/// id), the simulator and its `operators` (by name), each pinned to its
/// own keys and to what its role reads. Refuses a name that is not a key
/// segment, is [`RESERVED`], or is given twice.
pub fn mission_acl(
    mission: &str,
    robots: &[String],
    operators: &[String],
) -> Result<Value, ZenohError> {
    if !keys::valid_segment(mission) {
        return Err(refused(format!(
            "mission name `{mission}` cannot be a key segment (no `/ * $ ? #` or spaces)"
        )));
    }
    let mut seen = std::collections::BTreeMap::new();
    for (kind, name) in robots
        .iter()
        .map(|r| ("robot", r))
        .chain(operators.iter().map(|o| ("operator", o)))
    {
        if !keys::valid_segment(name) {
            return Err(refused(format!(
                "{kind} `{name}` cannot be a key segment (no `/ * $ ? #` or spaces)"
            )));
        }
        if RESERVED.contains(&name.as_str()) {
            return Err(refused(format!(
                "{kind} `{name}`: the name is reserved ({})",
                RESERVED.join(", ")
            )));
        }
        if let Some(other) = seen.insert(name.as_str(), kind) {
            return Err(refused(format!(
                "`{name}` is named twice (a {other} and a {kind}): every participant needs a name of its own"
            )));
        }
    }
    let m = mission;
    let status = keys::status(m);
    let start = keys::start(m);
    let mut participants = Vec::new();
    for robot in robots {
        let reads = vec![
            keys::inbox(m, robot),
            keys::world(m),
            keys::events(m),
            status.clone(),
            start.clone(),
        ];
        let mut grants = common(m, robot, reads);
        grants.push(find_mission());
        participants.push((robot.as_str(), grants));
    }
    let reads = vec![keys::all_commands(m), status.clone(), start.clone()];
    participants.push((keys::SIMULATOR, common(m, keys::SIMULATOR, reads)));
    for operator in operators {
        let control = format!("{}/{m}/{operator}/control", keys::ROOT);
        let mut grants = common(m, operator, vec![status.clone(), start.clone()]);
        grants.push(find_mission());
        grants.push(Grant {
            what: "control",
            messages: &["query"],
            flow: "ingress",
            keys: vec![control.clone()],
        });
        grants.push(Grant {
            what: "control-replies",
            messages: &["reply"],
            flow: "egress",
            keys: vec![control],
        });
        // Where the coordinator's queryable is (`adaptask/m/*/control`).
        grants.push(Grant {
            what: "control-queryable",
            messages: &["declare_queryable"],
            flow: "egress",
            keys: vec![format!("{}/{m}/*/control", keys::ROOT)],
        });
        participants.push((operator.as_str(), grants));
    }

    let routes = "routes";
    let mut rules = vec![json!({
        "id": routes,
        "messages": ["declare_subscriber"],
        "flows": ["egress"],
        "permission": "allow",
        "key_exprs": [format!("{}/{m}/**", keys::ROOT)],
    })];
    let mut subjects = Vec::new();
    let mut policies = Vec::new();
    for (name, grants) in participants {
        let mut ids = vec![routes.to_string()];
        for grant in grants {
            let id = format!("{name}/{}", grant.what);
            rules.push(json!({
                "id": id,
                "messages": grant.messages,
                "flows": [grant.flow],
                "permission": "allow",
                "key_exprs": grant.keys,
            }));
            ids.push(id);
        }
        subjects.push(json!({ "id": name, "cert_common_names": [name] }));
        policies.push(json!({ "id": name, "rules": ids, "subjects": [name] }));
    }
    Ok(json!({
        "enabled": true,
        "default_permission": "deny",
        "rules": rules,
        "subjects": subjects,
        "policies": policies,
    }))
}

/// What one rule lets a participant do.
struct Grant {
    /// The rule's id after the participant's name.
    what: &'static str,
    /// Zenoh's message kinds.
    messages: &'static [&'static str],
    /// `ingress` (from the participant) or `egress` (to it).
    flow: &'static str,
    /// The key expressions (each must include a message's key).
    keys: Vec<String>,
}

/// Looking for the mission by the coordinator's token (a robot or an
/// operator given only the coordinator's endpoint): the answer is filtered
/// by the `tokens` grant, so only this mission's coordinator is seen.
fn find_mission() -> Grant {
    Grant {
        what: "find-mission",
        messages: &["liveliness_query"],
        flow: "ingress",
        keys: vec![format!("{}/*/{}/alive", keys::ROOT, keys::COORDINATOR)],
    }
}

/// What every participant `name` may do: speak under its own segment,
/// subscribe to and receive `reads`, follow presence.
fn common(m: &str, name: &str, reads: Vec<String>) -> Vec<Grant> {
    let alive = keys::everyone_alive(m);
    vec![
        Grant {
            what: "own",
            messages: &["put", "liveliness_token"],
            flow: "ingress",
            keys: vec![format!("{}/{m}/{name}/**", keys::ROOT)],
        },
        Grant {
            what: "subscribe",
            messages: &["declare_subscriber"],
            flow: "ingress",
            keys: reads.clone(),
        },
        Grant {
            what: "receive",
            messages: &["put"],
            flow: "egress",
            keys: reads,
        },
        Grant {
            what: "presence",
            messages: &["declare_liveliness_subscriber", "liveliness_query"],
            flow: "ingress",
            keys: vec![alive.clone()],
        },
        Grant {
            what: "tokens",
            messages: &["liveliness_token"],
            flow: "egress",
            keys: vec![alive],
        },
    ]
}

fn refused(reason: String) -> ZenohError {
    ZenohError::Config(format!("access control: {reason}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use zenoh::key_expr::KeyExpr;

    /// Whether the ACL lets `subject` do `message` on `key` in `flow`, as
    /// zenoh decides it with default deny and allow rules only: some rule
    /// of its policies lists the message and flow and a key expression
    /// that includes `key`.
    fn allows(acl: &Value, subject: &str, flow: &str, message: &str, key: &str) -> bool {
        let key = KeyExpr::try_from(key.to_string()).expect("a key expression");
        let rules = acl["rules"].as_array().expect("rules");
        let has = |v: &Value, s: &str| {
            v.as_array()
                .expect("a list")
                .iter()
                .any(|x| x.as_str() == Some(s))
        };
        acl["policies"]
            .as_array()
            .expect("policies")
            .iter()
            .filter(|p| has(&p["subjects"], subject))
            .flat_map(|p| p["rules"].as_array().expect("rule ids").clone())
            .filter_map(|id| rules.iter().find(|r| r["id"] == id))
            .filter(|r| has(&r["messages"], message) && has(&r["flows"], flow))
            .flat_map(|r| r["key_exprs"].as_array().expect("keys").clone())
            .any(|k| {
                KeyExpr::try_from(k.as_str().expect("a key").to_string())
                    .expect("a rule's key expression")
                    .includes(&key)
            })
    }

    fn acl() -> Value {
        mission_acl(
            "m",
            &["r1".to_string(), "r2".to_string()],
            &["alice".to_string()],
        )
        .expect("an ACL")
    }

    #[test]
    fn each_participant_speaks_only_for_itself() {
        let acl = acl();
        assert_eq!(acl["default_permission"], "deny");
        assert_eq!(acl["enabled"], true);
        let put = |who: &str, key: &str| allows(&acl, who, "ingress", "put", key);
        assert!(put("r1", "adaptask/m/r1/to/coordinator"));
        assert!(put("r1", "adaptask/m/r1/to/r2"));
        assert!(put("r1", "adaptask/m/r1/commands"));
        assert!(!put("r1", "adaptask/m/r2/to/coordinator"));
        assert!(!put("r1", "adaptask/m/coordinator/to/r2"));
        assert!(!put("r1", "adaptask/m/simulator/world"));
        assert!(!put("r1", "adaptask/m/status"));
        assert!(!put("r1", "adaptask/other/r1/to/coordinator"));
        assert!(!put("r1", "adaptask/m/*/to/coordinator"));
        assert!(put("simulator", "adaptask/m/simulator/world"));
        assert!(!put("simulator", "adaptask/m/r1/commands"));
        assert!(!put("alice", "adaptask/m/status"));
        assert!(!put("mallory", "adaptask/m/mallory/to/coordinator"));
        let token = |who: &str, key: &str| allows(&acl, who, "ingress", "liveliness_token", key);
        assert!(token("r1", "adaptask/m/r1/alive"));
        assert!(!token("r1", "adaptask/m/coordinator/alive"));
        assert!(token("alice", "adaptask/m/alice/alive"));
    }

    #[test]
    fn each_role_reads_what_it_needs_and_nothing_else() {
        let acl = acl();
        let sub = |who: &str, key: &str| allows(&acl, who, "ingress", "declare_subscriber", key);
        let gets = |who: &str, key: &str| allows(&acl, who, "egress", "put", key);
        for key in [
            "adaptask/m/*/to/r1",
            "adaptask/m/simulator/world",
            "adaptask/m/simulator/events",
            "adaptask/m/status",
            "adaptask/m/coordinator/start",
        ] {
            assert!(sub("r1", key), "{key}");
        }
        assert!(gets("r1", "adaptask/m/r2/to/r1"));
        assert!(!sub("r1", "adaptask/m/*/to/r2"));
        assert!(!gets("r1", "adaptask/m/coordinator/to/r2"));
        assert!(!sub("r1", "adaptask/m/*/commands"));
        assert!(!sub("r1", "adaptask/m/**"));
        assert!(sub("simulator", "adaptask/m/*/commands"));
        assert!(gets("simulator", "adaptask/m/r2/commands"));
        assert!(!sub("simulator", "adaptask/m/*/to/coordinator"));
        assert!(sub("alice", "adaptask/m/status"));
        assert!(!sub("alice", "adaptask/m/simulator/world"));
        assert!(allows(
            &acl,
            "alice",
            "ingress",
            "query",
            "adaptask/m/alice/control"
        ));
        assert!(!allows(
            &acl,
            "alice",
            "ingress",
            "query",
            "adaptask/m/bob/control"
        ));
        assert!(!allows(
            &acl,
            "r1",
            "ingress",
            "query",
            "adaptask/m/r1/control"
        ));
        for who in ["r1", "simulator", "alice"] {
            assert!(allows(
                &acl,
                who,
                "ingress",
                "declare_liveliness_subscriber",
                "adaptask/m/*/alive"
            ));
            assert!(allows(
                &acl,
                who,
                "egress",
                "liveliness_token",
                "adaptask/m/coordinator/alive"
            ));
            assert!(allows(
                &acl,
                who,
                "egress",
                "declare_subscriber",
                "adaptask/m/*/to/coordinator"
            ));
            assert!(!allows(
                &acl,
                who,
                "egress",
                "declare_subscriber",
                "adaptask/other/*/to/coordinator"
            ));
        }
        for who in ["r1", "alice"] {
            assert!(allows(
                &acl,
                who,
                "ingress",
                "liveliness_query",
                "adaptask/*/coordinator/alive"
            ));
        }
        assert!(!allows(
            &acl,
            "r1",
            "ingress",
            "liveliness_query",
            "adaptask/*/*/alive"
        ));
    }

    #[test]
    fn names_must_be_segments_of_their_own() {
        let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
        for (robots, operators) in [
            (s(&["r1", "r1"]), s(&[])),
            (s(&["r1"]), s(&["r1"])),
            (s(&["simulator"]), s(&[])),
            (s(&[]), s(&["coordinator"])),
            (s(&["status"]), s(&[])),
            (s(&["a/b"]), s(&[])),
            (s(&[]), s(&["*"])),
        ] {
            let err = mission_acl("m", &robots, &operators).expect_err("refused");
            assert!(err.to_string().contains("access control"), "{err}");
        }
        assert!(mission_acl("a b", &[], &[]).is_err());
        let acl = mission_acl("m", &[], &[]).expect("the simulator alone");
        assert_eq!(acl["subjects"].as_array().map(Vec::len), Some(1));
    }

    #[test]
    fn zenoh_takes_it() {
        let mut config = crate::SessionConfig::router(vec!["tcp/127.0.0.1:0".into()]);
        config.acl = Some(acl());
        let err = config.zenoh_config().expect_err("no certificates");
        assert!(err.to_string().contains("--certs"), "{err}");
        config.tls = Some(crate::TlsFiles {
            ca: "ca.pem".into(),
            certificate: "coordinator.pem".into(),
            key: "coordinator.key".into(),
        });
        let err = config.zenoh_config().expect_err("a plaintext endpoint");
        assert!(err.to_string().contains("quic/ (or tls/) only"), "{err}");
        config.listen = vec!["tls/127.0.0.1:0".into()];
        let zenoh = config.zenoh_config().expect("a valid zenoh config");
        let section = zenoh.get_json("access_control").expect("the section");
        let back: Value = serde_json::from_str(&section).expect("JSON");
        assert_eq!(back["default_permission"], "deny");
        assert_eq!(back["policies"].as_array().map(Vec::len), Some(4));
    }
}
