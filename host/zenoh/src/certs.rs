//! A mission's certificates (`adaptask certs`): one CA per mission, one key
//! and certificate per participant, signed by it.
//!
//! A certificates directory holds `ca.pem` (the CA's certificate) and
//! `ca.key` (its private key, which never leaves the CA's host), and for
//! each participant `NAME.pem` and `NAME.key`. A participant's certificate
//! names it by its common name (`CN=NAME`, the subject that Zenoh's access
//! control matches) and a DNS subject-alt-name `NAME`; an operator's also
//! carries `OU=operator`. Keys are ECDSA P-256 (ring), written mode 0600.
//!
//! [`init`] and [`issue`] never overwrite: they refuse, writing nothing,
//! when the files they would write exist. [`load`] is the participant's
//! side: its three files, checked before it connects (present, the
//! certificate signed by the CA, the key its own, in its validity, naming
//! this participant in this role).

use std::fs::File;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

use rcgen::{
    BasicConstraints, CertificateParams, DnType, ExtendedKeyUsagePurpose, IsCa, Issuer, KeyPair,
    KeyUsagePurpose, PKCS_ECDSA_P256_SHA256, SanType,
};
use x509_parser::certificate::X509Certificate;
use x509_parser::pem::Pem;

use crate::config::TlsFiles;
use crate::keys;

/// The CA's certificate in a certificates directory.
pub const CA_CERTIFICATE: &str = "ca.pem";
/// The CA's private key in a certificates directory.
pub const CA_KEY: &str = "ca.key";
/// The organizational unit that marks an operator's certificate.
pub const OPERATOR_UNIT: &str = "operator";
/// The CA's common name.
pub const CA_COMMON_NAME: &str = "adaptask mission CA";
/// The organization of every certificate.
pub const ORGANIZATION: &str = "adaptask";
/// How long a CA is valid.
pub const CA_VALIDITY: Duration = Duration::from_secs(10 * 365 * 24 * 3600);
/// How long a participant's certificate is valid (at most as long as its CA).
pub const PARTICIPANT_VALIDITY: Duration = Duration::from_secs(5 * 365 * 24 * 3600);
/// How far back a new certificate's validity starts (clocks of hosts differ).
const CLOCK_SKEW: Duration = Duration::from_secs(3600);

/// What a participant's certificate lets it be.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// A robot, the coordinator or the simulator.
    Participant,
    /// An operator (`OU=operator`).
    Operator,
}

impl std::fmt::Display for Role {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Role::Participant => "participant",
            Role::Operator => "operator",
        })
    }
}

/// Who a certificate names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Identity {
    /// Its subject's common name: the participant's name.
    pub common_name: String,
    /// Its role.
    pub role: Role,
}

/// The two files [`init`] or [`issue`] wrote.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Written {
    /// The certificate (PEM).
    pub certificate: PathBuf,
    /// The private key (PEM, mode 0600).
    pub key: PathBuf,
}

/// What went wrong with a certificates directory.
#[derive(Debug, thiserror::Error)]
pub enum CertError {
    /// A file to write is already there (nothing was written).
    #[error("{} already exists: {what}; nothing written", path.display())]
    Exists {
        /// The file.
        path: PathBuf,
        /// What it holds and what to do.
        what: String,
    },
    /// A file to read is not there.
    #[error("{} is missing: {hint}", path.display())]
    Missing {
        /// The file.
        path: PathBuf,
        /// How to get it.
        hint: String,
    },
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// A name that cannot be a participant's.
    #[error("`{name}` cannot be a participant's name: {reason}")]
    Name {
        /// The name.
        name: String,
        /// Why not.
        reason: &'static str,
    },
    /// A file that is not what it should be.
    #[error("{}: {reason}", path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },
    /// A certificate of another participant.
    #[error(
        "{} is the certificate of `{found}`, not of `{expected}`: give `{expected}` its own (on the CA's host: `adaptask certs issue DIR --name {expected}`)",
        path.display()
    )]
    WrongName {
        /// The certificate.
        path: PathBuf,
        /// The participant's name.
        expected: String,
        /// The certificate's common name.
        found: String,
    },
    /// A certificate of another role.
    #[error("{}: {}", path.display(), wrong_role(name, *expected))]
    WrongRole {
        /// The certificate.
        path: PathBuf,
        /// The participant's name.
        name: String,
        /// The role it is started in.
        expected: Role,
        /// The certificate's role.
        found: Role,
    },
    /// rcgen could not make a key or certificate.
    #[error("cannot make {what}: {reason}")]
    Generate {
        /// What.
        what: String,
        /// rcgen's error.
        reason: String,
    },
}

fn wrong_role(name: &str, expected: Role) -> String {
    match expected {
        Role::Participant => format!(
            "an operator's certificate, but `{name}` is started as a robot, the coordinator or the simulator"
        ),
        Role::Operator => format!(
            "not an operator's certificate (issue `{name}`'s with `adaptask certs issue DIR --name {name} --operator`)"
        ),
    }
}

/// The participant's certificate in `dir`.
pub fn certificate_path(dir: &Path, name: &str) -> PathBuf {
    dir.join(format!("{name}.pem"))
}

/// The participant's private key in `dir`.
pub fn key_path(dir: &Path, name: &str) -> PathBuf {
    dir.join(format!("{name}.key"))
}

/// The TLS files of participant `name` in `dir` (paths only; [`load`] checks them).
pub fn tls_files(dir: &Path, name: &str) -> TlsFiles {
    TlsFiles {
        ca: dir.join(CA_CERTIFICATE),
        certificate: certificate_path(dir, name),
        key: key_path(dir, name),
    }
}

/// Checks that `name` can be a participant's certificate name: a key
/// segment ([`keys::valid_segment`]) and not `ca`.
pub fn check_name(name: &str) -> Result<(), CertError> {
    let reason = if !keys::valid_segment(name) {
        "it must be one key segment: not empty, no `/ * $ ? #` or spaces"
    } else if name == "ca" {
        "`ca` names the mission CA's files"
    } else if name.starts_with('.') {
        "it would be a hidden file"
    } else {
        return Ok(());
    };
    Err(CertError::Name {
        name: name.to_string(),
        reason,
    })
}

/// Makes a mission CA in `dir` (created if missing, mode 0700):
/// `ca.pem` and `ca.key`. Refuses if either exists.
pub fn init(dir: &Path) -> Result<Written, CertError> {
    let written = Written {
        certificate: dir.join(CA_CERTIFICATE),
        key: dir.join(CA_KEY),
    };
    for path in [&written.certificate, &written.key] {
        refuse_existing(path, || {
            format!(
                "{} already holds a mission CA (remove its ca.pem and ca.key to make another, which voids every certificate it signed)",
                dir.display()
            )
        })?;
    }
    let key = new_key("the CA's key")?;
    let mut params = CertificateParams::default();
    params.distinguished_name = rcgen::DistinguishedName::new();
    params
        .distinguished_name
        .push(DnType::CommonName, CA_COMMON_NAME);
    params
        .distinguished_name
        .push(DnType::OrganizationName, ORGANIZATION);
    params.is_ca = IsCa::Ca(BasicConstraints::Constrained(0));
    params.key_usages = vec![
        KeyUsagePurpose::KeyCertSign,
        KeyUsagePurpose::CrlSign,
        KeyUsagePurpose::DigitalSignature,
    ];
    let now = unix_now();
    set_validity(
        &mut params,
        now.saturating_sub(CLOCK_SKEW),
        now + CA_VALIDITY,
    );
    let certificate = params
        .self_signed(&key)
        .map_err(|e| generate("the CA's certificate", e))?;
    create_private_dir(dir)?;
    write_pair(&written, &key.serialize_pem(), &certificate.pem())?;
    Ok(written)
}

/// Makes participant `name`'s key and certificate in `dir`, signed by the
/// CA there: `NAME.pem` and `NAME.key`. Refuses if either exists.
pub fn issue(dir: &Path, name: &str, role: Role) -> Result<Written, CertError> {
    check_name(name)?;
    let ca_pem = read_ca_file(dir, CA_CERTIFICATE)?;
    let ca_key_pem = read_ca_file(dir, CA_KEY)?;
    let written = Written {
        certificate: certificate_path(dir, name),
        key: key_path(dir, name),
    };
    for path in [&written.certificate, &written.key] {
        refuse_existing(path, || {
            format!(
                "`{name}` already has a certificate (remove {name}.pem and {name}.key to issue another)"
            )
        })?;
    }
    let ca_key_path = dir.join(CA_KEY);
    let ca_key = KeyPair::from_pem(&ca_key_pem).map_err(|e| CertError::Invalid {
        path: ca_key_path.clone(),
        reason: format!("not a private key: {e}"),
    })?;
    let ca_path = dir.join(CA_CERTIFICATE);
    let ca_not_after = {
        let pem = parse_pem(&ca_path, &ca_pem)?;
        let ca = parse_certificate(&ca_path, &pem)?;
        if !same_key(&ca, &ca_key) {
            return Err(CertError::Invalid {
                path: ca_key_path,
                reason: format!("not the key of {}", ca_path.display()),
            });
        }
        u64::try_from(ca.validity().not_after.timestamp()).unwrap_or(0)
    };
    let issuer = Issuer::from_ca_cert_pem(&ca_pem, ca_key).map_err(|e| CertError::Invalid {
        path: ca_path,
        reason: format!("not a CA certificate: {e}"),
    })?;
    let key = new_key(&format!("`{name}`'s key"))?;
    let mut params = CertificateParams::default();
    params.distinguished_name = rcgen::DistinguishedName::new();
    params.distinguished_name.push(DnType::CommonName, name);
    params
        .distinguished_name
        .push(DnType::OrganizationName, ORGANIZATION);
    if role == Role::Operator {
        params
            .distinguished_name
            .push(DnType::OrganizationalUnitName, OPERATOR_UNIT);
    }
    let dns = name.to_string().try_into().map_err(|e| CertError::Name {
        name: name.to_string(),
        reason: match e {
            rcgen::Error::InvalidAsn1String(_) => "a DNS name is ASCII only",
            _ => "it cannot be a DNS subject-alt-name",
        },
    })?;
    params.subject_alt_names = vec![SanType::DnsName(dns)];
    params.is_ca = IsCa::ExplicitNoCa;
    params.key_usages = vec![KeyUsagePurpose::DigitalSignature];
    // The coordinator's router serves TLS and every client authenticates:
    // one certificate serves both ends.
    params.extended_key_usages = vec![
        ExtendedKeyUsagePurpose::ServerAuth,
        ExtendedKeyUsagePurpose::ClientAuth,
    ];
    params.use_authority_key_identifier_extension = true;
    let now = unix_now();
    let until = (now + PARTICIPANT_VALIDITY).min(Duration::from_secs(ca_not_after));
    set_validity(&mut params, now.saturating_sub(CLOCK_SKEW), until);
    let certificate = params
        .signed_by(&key, &issuer)
        .map_err(|e| generate(&format!("`{name}`'s certificate"), e))?;
    write_pair(&written, &key.serialize_pem(), &certificate.pem())?;
    Ok(written)
}

/// Who the certificate at `path` names.
pub fn identity(path: &Path) -> Result<Identity, CertError> {
    let text = read(path, || "no certificate there".into())?;
    let pem = parse_pem(path, &text)?;
    let certificate = parse_certificate(path, &pem)?;
    identity_of(path, &certificate)
}

/// Participant `name`'s TLS files in `dir`, checked: all three present,
/// the certificate signed by the CA, in its validity, naming `name` (its
/// common name) in `role`, and the key its own.
pub fn load(dir: &Path, name: &str, role: Role) -> Result<TlsFiles, CertError> {
    check_name(name)?;
    let files = tls_files(dir, name);
    let issue_command = match role {
        Role::Participant => format!("adaptask certs issue {} --name {name}", dir.display()),
        Role::Operator => format!(
            "adaptask certs issue {} --name {name} --operator",
            dir.display()
        ),
    };
    let ca_text = read(&files.ca, || {
        format!(
            "copy ca.pem from the mission CA's directory (made by `adaptask certs init {}`)",
            dir.display()
        )
    })?;
    let hint = || format!("make it on the CA's host with `{issue_command}` and copy it here");
    let cert_text = read(&files.certificate, hint)?;
    let key_text = read(&files.key, hint)?;

    let ca_pem = parse_pem(&files.ca, &ca_text)?;
    let ca = parse_certificate(&files.ca, &ca_pem)?;
    let pem = parse_pem(&files.certificate, &cert_text)?;
    let certificate = parse_certificate(&files.certificate, &pem)?;
    let invalid = |path: &Path, reason: String| CertError::Invalid {
        path: path.to_path_buf(),
        reason,
    };
    if certificate.verify_signature(Some(ca.public_key())).is_err() {
        return Err(invalid(
            &files.certificate,
            format!(
                "not signed by the mission CA {} (issue it again with `{issue_command}`)",
                files.ca.display()
            ),
        ));
    }
    if !certificate.validity().is_valid() {
        return Err(invalid(
            &files.certificate,
            format!(
                "valid only from {} to {} (issue it again with `{issue_command}`)",
                certificate.validity().not_before,
                certificate.validity().not_after
            ),
        ));
    }
    let identity = identity_of(&files.certificate, &certificate)?;
    if identity.common_name != name {
        return Err(CertError::WrongName {
            path: files.certificate.clone(),
            expected: name.to_string(),
            found: identity.common_name,
        });
    }
    if identity.role != role {
        return Err(CertError::WrongRole {
            path: files.certificate.clone(),
            name: name.to_string(),
            expected: role,
            found: identity.role,
        });
    }
    let key = KeyPair::from_pem(&key_text)
        .map_err(|e| invalid(&files.key, format!("not a private key: {e}")))?;
    if !same_key(&certificate, &key) {
        return Err(invalid(
            &files.key,
            format!("not the key of {}", files.certificate.display()),
        ));
    }
    Ok(files)
}

fn identity_of(path: &Path, certificate: &X509Certificate<'_>) -> Result<Identity, CertError> {
    let subject = certificate.subject();
    let common_name = subject
        .iter_common_name()
        .next()
        .and_then(|cn| cn.as_str().ok())
        .ok_or_else(|| CertError::Invalid {
            path: path.to_path_buf(),
            reason: "its subject has no common name".into(),
        })?;
    let operator = subject
        .iter_organizational_unit()
        .any(|ou| ou.as_str().is_ok_and(|ou| ou == OPERATOR_UNIT));
    Ok(Identity {
        common_name: common_name.to_string(),
        role: if operator {
            Role::Operator
        } else {
            Role::Participant
        },
    })
}

/// Whether `key` is the private key of `certificate`'s public key.
fn same_key(certificate: &X509Certificate<'_>, key: &KeyPair) -> bool {
    certificate.public_key().subject_public_key.data.as_ref() == key.public_key_raw()
}

fn parse_pem(path: &Path, text: &str) -> Result<Pem, CertError> {
    let (_, pem) =
        x509_parser::pem::parse_x509_pem(text.as_bytes()).map_err(|e| CertError::Invalid {
            path: path.to_path_buf(),
            reason: format!("not a PEM certificate: {e}"),
        })?;
    if pem.label != "CERTIFICATE" {
        return Err(CertError::Invalid {
            path: path.to_path_buf(),
            reason: format!("a PEM `{}`, not a CERTIFICATE", pem.label),
        });
    }
    Ok(pem)
}

fn parse_certificate<'a>(path: &Path, pem: &'a Pem) -> Result<X509Certificate<'a>, CertError> {
    pem.parse_x509().map_err(|e| CertError::Invalid {
        path: path.to_path_buf(),
        reason: format!("not an X.509 certificate: {e}"),
    })
}

fn read(path: &Path, hint: impl FnOnce() -> String) -> Result<String, CertError> {
    match std::fs::read_to_string(path) {
        Ok(text) => Ok(text),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Err(CertError::Missing {
            path: path.to_path_buf(),
            hint: hint(),
        }),
        Err(source) => Err(CertError::Io {
            path: path.to_path_buf(),
            source,
        }),
    }
}

fn read_ca_file(dir: &Path, file: &str) -> Result<String, CertError> {
    read(&dir.join(file), || {
        format!(
            "{} holds no mission CA: make one with `adaptask certs init {}`",
            dir.display(),
            dir.display()
        )
    })
}

fn refuse_existing(path: &Path, what: impl FnOnce() -> String) -> Result<(), CertError> {
    match std::fs::symlink_metadata(path) {
        Ok(_) => Err(CertError::Exists {
            path: path.to_path_buf(),
            what: what(),
        }),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(source) => Err(CertError::Io {
            path: path.to_path_buf(),
            source,
        }),
    }
}

fn new_key(what: &str) -> Result<KeyPair, CertError> {
    KeyPair::generate_for(&PKCS_ECDSA_P256_SHA256).map_err(|e| generate(what, e))
}

fn generate(what: &str, e: rcgen::Error) -> CertError {
    CertError::Generate {
        what: what.to_string(),
        reason: e.to_string(),
    }
}

/// Seconds since the Unix epoch, now.
fn unix_now() -> Duration {
    SystemTime::now()
        .duration_since(SystemTime::UNIX_EPOCH)
        .unwrap_or_default()
}

/// Sets the validity from `from` to `until` (since the Unix epoch).
fn set_validity(params: &mut CertificateParams, from: Duration, until: Duration) {
    params.not_before = rcgen::date_time_ymd(1970, 1, 1) + from;
    params.not_after = rcgen::date_time_ymd(1970, 1, 1) + until;
}

fn create_private_dir(dir: &Path) -> Result<(), CertError> {
    if dir.is_dir() {
        return Ok(());
    }
    let mut builder = std::fs::DirBuilder::new();
    builder.recursive(true);
    #[cfg(unix)]
    std::os::unix::fs::DirBuilderExt::mode(&mut builder, 0o700);
    builder.create(dir).map_err(|source| CertError::Io {
        path: dir.to_path_buf(),
        source,
    })
}

/// Writes the key (0600) then the certificate; neither may exist. If the
/// certificate cannot be written, the key is removed again.
fn write_pair(written: &Written, key: &str, certificate: &str) -> Result<(), CertError> {
    write_new(&written.key, key, 0o600)?;
    if let Err(e) = write_new(&written.certificate, certificate, 0o644) {
        let _ = std::fs::remove_file(&written.key);
        return Err(e);
    }
    Ok(())
}

fn write_new(path: &Path, contents: &str, mode: u32) -> Result<(), CertError> {
    let io = |source| CertError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut options = File::options();
    options.write(true).create_new(true);
    #[cfg(unix)]
    std::os::unix::fs::OpenOptionsExt::mode(&mut options, mode);
    #[cfg(not(unix))]
    let _ = mode;
    let mut file = options.open(path).map_err(io)?;
    file.write_all(contents.as_bytes())
        .and_then(|()| file.sync_all())
        .map_err(io)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    fn mode(path: &Path) -> u32 {
        use std::os::unix::fs::PermissionsExt as _;
        std::fs::metadata(path)
            .expect("metadata")
            .permissions()
            .mode()
            & 0o777
    }

    #[test]
    fn a_ca_signs_participants_that_load_under_their_own_name_only() {
        let dir = tempfile::tempdir().expect("tempdir");
        let certs = dir.path().join("certs");
        let ca = init(&certs).expect("a CA");
        #[cfg(unix)]
        {
            assert_eq!(mode(&ca.key), 0o600);
            assert_eq!(mode(&certs), 0o700);
        }
        let ca_identity = identity(&ca.certificate).expect("the CA's identity");
        assert_eq!(ca_identity.common_name, CA_COMMON_NAME);

        let robot = issue(&certs, "turtlebot1", Role::Participant).expect("issued");
        #[cfg(unix)]
        assert_eq!(mode(&robot.key), 0o600);
        assert_eq!(
            identity(&robot.certificate).expect("identity"),
            Identity {
                common_name: "turtlebot1".into(),
                role: Role::Participant
            }
        );
        let files = load(&certs, "turtlebot1", Role::Participant).expect("loads");
        assert_eq!(files, tls_files(&certs, "turtlebot1"));

        let alice = issue(&certs, "alice", Role::Operator).expect("issued");
        assert_eq!(
            identity(&alice.certificate).expect("identity").role,
            Role::Operator
        );
        load(&certs, "alice", Role::Operator).expect("an operator loads");
        let err = load(&certs, "alice", Role::Participant).expect_err("wrong role");
        assert!(matches!(err, CertError::WrongRole { .. }), "{err}");

        // turtlebot2's certificate in turtlebot1's place.
        issue(&certs, "turtlebot2", Role::Participant).expect("issued");
        std::fs::copy(
            certs.join("turtlebot2.pem"),
            certs.join("turtlebot1.pem.new"),
        )
        .expect("copy");
        std::fs::rename(
            certs.join("turtlebot1.pem.new"),
            certs.join("turtlebot1.pem"),
        )
        .expect("rename");
        let err = load(&certs, "turtlebot1", Role::Participant).expect_err("wrong name");
        let text = err.to_string();
        assert!(
            text.contains("`turtlebot2`") && text.contains("`turtlebot1`"),
            "{text}"
        );
    }

    #[test]
    fn nothing_is_overwritten_and_missing_files_say_how_to_make_them() {
        let dir = tempfile::tempdir().expect("tempdir");
        let certs = dir.path();
        let err = issue(certs, "r1", Role::Participant).expect_err("no CA yet");
        assert!(err.to_string().contains("adaptask certs init"), "{err}");

        let ca = init(certs).expect("a CA");
        let before = std::fs::read(&ca.certificate).expect("read");
        let err = init(certs).expect_err("a second CA");
        assert!(matches!(err, CertError::Exists { .. }), "{err}");
        assert_eq!(std::fs::read(&ca.certificate).expect("read"), before);

        issue(certs, "r1", Role::Participant).expect("issued");
        let key = std::fs::read(certs.join("r1.key")).expect("read");
        let err = issue(certs, "r1", Role::Operator).expect_err("r1 again");
        assert!(matches!(err, CertError::Exists { .. }), "{err}");
        assert_eq!(std::fs::read(certs.join("r1.key")).expect("read"), key);

        for bad in ["ca", "", "a/b", "r*", "two words", ".hidden"] {
            assert!(
                matches!(
                    issue(certs, bad, Role::Participant),
                    Err(CertError::Name { .. })
                ),
                "{bad:?}"
            );
        }

        let err = load(certs, "r2", Role::Participant).expect_err("r2 has none");
        let text = err.to_string();
        assert!(
            text.contains("r2.pem")
                && text.contains("adaptask certs issue")
                && text.contains("--name r2"),
            "{text}"
        );
        let err = load(certs, "bob", Role::Operator).expect_err("bob has none");
        assert!(err.to_string().contains("--operator"), "{err}");
    }

    #[test]
    fn a_certificate_of_another_ca_or_a_foreign_key_is_refused() {
        let dir = tempfile::tempdir().expect("tempdir");
        let mine = dir.path().join("mine");
        let theirs = dir.path().join("theirs");
        init(&mine).expect("a CA");
        init(&theirs).expect("another CA");
        issue(&theirs, "r1", Role::Participant).expect("issued");
        for file in ["r1.pem", "r1.key"] {
            std::fs::copy(theirs.join(file), mine.join(file)).expect("copy");
        }
        let err = load(&mine, "r1", Role::Participant).expect_err("another CA's");
        assert!(
            err.to_string().contains("not signed by the mission CA"),
            "{err}"
        );

        issue(&mine, "r2", Role::Participant).expect("issued");
        std::fs::remove_file(mine.join("r2.key")).expect("remove");
        std::fs::copy(theirs.join("r1.key"), mine.join("r2.key")).expect("copy");
        let err = load(&mine, "r2", Role::Participant).expect_err("not its key");
        assert!(err.to_string().contains("not the key of"), "{err}");
    }
}
