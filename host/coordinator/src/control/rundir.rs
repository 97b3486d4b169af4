//! Where runs live: `$XDG_RUNTIME_DIR/adaptask/<mission>/` when
//! `XDG_RUNTIME_DIR` is set, else `/tmp/adaptask-<uid>/<mission>/`; each
//! directory private to the user (mode 0700, owned by them).

use std::fs;
use std::os::unix::fs::{DirBuilderExt, MetadataExt, PermissionsExt};
use std::path::{Path, PathBuf};

use super::ControlError;

/// The control socket's file name in a run directory.
pub const SOCKET_NAME: &str = "control.sock";

/// The user's (effective) uid, without unsafe code: from `/proc/self/status`,
/// else from the owner of a file created for the purpose.
pub fn current_uid() -> Result<u32, ControlError> {
    if let Ok(status) = fs::read_to_string("/proc/self/status")
        && let Some(uid) = status
            .lines()
            .find_map(|l| l.strip_prefix("Uid:"))
            .and_then(|rest| rest.split_whitespace().nth(1))
            .and_then(|euid| euid.parse().ok())
    {
        return Ok(uid);
    }
    let probe = std::env::temp_dir().join(format!(".adaptask-uid-{}", std::process::id()));
    let file = fs::File::create(&probe).map_err(|source| ControlError::NoRunRoot {
        reason: format!(
            "cannot create {} to learn the uid: {source}",
            probe.display()
        ),
    })?;
    let uid = file.metadata().map(|m| m.uid());
    let _ = fs::remove_file(&probe);
    uid.map_err(|source| ControlError::NoRunRoot {
        reason: format!("cannot read the owner of {}: {source}", probe.display()),
    })
}

/// The directory every run's directory is in.
pub fn run_root() -> Result<PathBuf, ControlError> {
    match std::env::var_os("XDG_RUNTIME_DIR") {
        Some(dir) if Path::new(&dir).is_absolute() => Ok(PathBuf::from(dir).join("adaptask")),
        _ => Ok(PathBuf::from(format!("/tmp/adaptask-{}", current_uid()?))),
    }
}

/// A mission name as one path component (anything but `A-Za-z0-9._-` becomes `_`).
pub fn dir_name(mission: &str) -> String {
    let name: String = mission
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-') {
                c
            } else {
                '_'
            }
        })
        .collect();
    if name.is_empty() || name.chars().all(|c| c == '.') {
        "_".to_string()
    } else {
        name
    }
}

/// The default run directory of `mission`.
pub fn run_dir(mission: &str) -> Result<PathBuf, ControlError> {
    Ok(run_root()?.join(dir_name(mission)))
}

/// The control socket of the run in `dir`.
pub fn socket_in(dir: &Path) -> PathBuf {
    dir.join(SOCKET_NAME)
}

/// Creates `dir` (and a missing parent) with mode 0700; an existing one must
/// be a directory owned by the user, and is set to 0700.
pub fn create_private_dir(dir: &Path) -> Result<(), ControlError> {
    let uid = current_uid()?;
    private_dir(dir, uid, 2)
}

fn private_dir(dir: &Path, uid: u32, parents: usize) -> Result<(), ControlError> {
    if parents > 0
        && let Some(parent) = dir.parent()
        && !parent.as_os_str().is_empty()
        && !parent.exists()
    {
        private_dir(parent, uid, parents - 1)?;
    }
    let io = |what: &'static str| {
        move |source| ControlError::Io {
            path: dir.to_path_buf(),
            what,
            source,
        }
    };
    match fs::DirBuilder::new().mode(0o700).create(dir) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
            let meta = fs::symlink_metadata(dir).map_err(io("reading the run directory"))?;
            if !meta.is_dir() {
                return Err(ControlError::Io {
                    path: dir.to_path_buf(),
                    what: "making the run directory",
                    source: std::io::Error::other("it exists and is not a directory"),
                });
            }
            if meta.uid() != uid {
                return Err(ControlError::NotOwned {
                    path: dir.to_path_buf(),
                    uid,
                    owner: meta.uid(),
                });
            }
            fs::set_permissions(dir, fs::Permissions::from_mode(0o700))
                .map_err(io("making the run directory private"))
        }
        Err(e) => Err(io("making the run directory")(e)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mission_names_become_one_path_component() {
        assert_eq!(dir_name("food-delivery"), "food-delivery");
        assert_eq!(dir_name("a/b c"), "a_b_c");
        assert_eq!(dir_name(".."), "_");
        assert_eq!(dir_name(""), "_");
    }

    #[test]
    fn the_uid_is_the_owner_of_a_new_file() {
        let dir = tempfile::tempdir().expect("tempdir");
        let file = dir.path().join("f");
        fs::write(&file, b"").expect("write");
        let owner = fs::metadata(&file).expect("meta").uid();
        assert_eq!(current_uid().expect("uid"), owner);
    }

    #[test]
    fn private_directories_are_0700() {
        let root = tempfile::tempdir().expect("tempdir");
        let dir = root.path().join("adaptask").join("m");
        create_private_dir(&dir).expect("created");
        for d in [&dir, &root.path().join("adaptask")] {
            let mode = fs::metadata(d).expect("meta").permissions().mode() & 0o777;
            assert_eq!(mode, 0o700, "{}", d.display());
        }
        // An existing directory with wider permissions is narrowed.
        fs::set_permissions(&dir, fs::Permissions::from_mode(0o755)).expect("chmod");
        create_private_dir(&dir).expect("again");
        let mode = fs::metadata(&dir).expect("meta").permissions().mode() & 0o777;
        assert_eq!(mode, 0o700);
    }
}
