//! componentize-py, the Python → component compiler: found or installed once
//! into a virtual environment of its own, at the pinned version.
//!
//! Where it comes from, first match wins:
//!
//! 1. `ADAPTASK_COMPONENTIZE_PY`: the path of a `componentize-py` executable
//!    (CI installs one itself); its version must be the pinned one.
//! 2. The tools folder (`--tools-dir`, else `ADAPTASK_TOOLS_DIR`, else
//!    `$XDG_CACHE_HOME/adaptask/tools`, else `$HOME/.cache/adaptask/tools`):
//!    `componentize-py-<version>/bin/componentize-py`, created with
//!    `python3 -m venv` and `pip install componentize-py==<version>` when it
//!    is missing (`ADAPTASK_PYTHON` names another interpreter). A file lock
//!    makes concurrent builds install it once.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::error::{Result, SdkError};

/// The componentize-py release adaptask builds Python plugins with.
pub const COMPONENTIZE_PY_VERSION: &str = "0.25.1";

/// The environment variable naming a componentize-py executable.
pub const EXECUTABLE_VAR: &str = "ADAPTASK_COMPONENTIZE_PY";
/// The environment variable naming the tools folder.
pub const TOOLS_DIR_VAR: &str = "ADAPTASK_TOOLS_DIR";
/// The environment variable naming the Python interpreter used to create the venv.
pub const PYTHON_VAR: &str = "ADAPTASK_PYTHON";

/// The file marking a complete installation inside the venv.
const INSTALLED_MARK: &str = ".adaptask-installed";

/// The default tools folder: `$XDG_CACHE_HOME/adaptask/tools`, else `$HOME/.cache/adaptask/tools`.
fn default_tools_dir() -> Option<PathBuf> {
    let base = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))?;
    Some(base.join("adaptask").join("tools"))
}

/// The componentize-py executable to use, installing it into the tools
/// folder first if it is not there.
pub fn componentize_py(tools_dir: Option<&Path>) -> Result<PathBuf> {
    if let Some(exe) = std::env::var_os(EXECUTABLE_VAR) {
        let exe = PathBuf::from(exe);
        check_version(&exe)
            .map_err(|e| SdkError::Invalid(format!("{EXECUTABLE_VAR}={}: {e}", exe.display())))?;
        return Ok(exe);
    }
    let tools = match tools_dir {
        Some(dir) => dir.to_path_buf(),
        None => std::env::var_os(TOOLS_DIR_VAR)
            .map(PathBuf::from)
            .or_else(default_tools_dir)
            .ok_or_else(|| {
                SdkError::Invalid(
                    "no tools folder for componentize-py: set ADAPTASK_TOOLS_DIR or HOME, or pass --tools-dir"
                        .into(),
                )
            })?,
    };
    install(&tools)
}

/// `<tools>/componentize-py-<version>`, installed if missing; returns its executable.
fn install(tools: &Path) -> Result<PathBuf> {
    std::fs::create_dir_all(tools).map_err(SdkError::io("create the tools folder", tools))?;
    let venv = tools.join(format!("componentize-py-{COMPONENTIZE_PY_VERSION}"));
    let exe = venv.join("bin").join("componentize-py");
    let lock_path = tools.join("componentize-py.lock");
    let lock = std::fs::File::create(&lock_path).map_err(SdkError::io("create", &lock_path))?;
    lock.lock().map_err(SdkError::io("lock", &lock_path))?;
    if venv.join(INSTALLED_MARK).is_file() && exe.is_file() {
        return Ok(exe);
    }
    if venv.exists() {
        // An interrupted installation: start again.
        std::fs::remove_dir_all(&venv).map_err(SdkError::io("remove the incomplete", &venv))?;
    }
    let python = std::env::var_os(PYTHON_VAR).unwrap_or_else(|| "python3".into());
    eprintln!(
        "installing componentize-py {COMPONENTIZE_PY_VERSION} into {} (once)",
        venv.display()
    );
    run(
        Command::new(&python).arg("-m").arg("venv").arg(&venv),
        &format!(
            "`{} -m venv` failed: install Python 3 with its venv module (e.g. python3-venv), or set {PYTHON_VAR} or {EXECUTABLE_VAR}",
            python.to_string_lossy()
        ),
    )?;
    run(
        Command::new(venv.join("bin").join("python"))
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
            ])
            .arg(format!("componentize-py=={COMPONENTIZE_PY_VERSION}")),
        &format!("pip could not install componentize-py {COMPONENTIZE_PY_VERSION} from PyPI"),
    )?;
    check_version(&exe)?;
    std::fs::write(venv.join(INSTALLED_MARK), COMPONENTIZE_PY_VERSION)
        .map_err(SdkError::io("write into", &venv))?;
    Ok(exe)
}

/// Runs `command`; on failure, `what` and the command's output.
pub(crate) fn run(command: &mut Command, what: &str) -> Result<()> {
    let out = command.output().map_err(|e| SdkError::Tool {
        what: format!("{what} (cannot start {:?}: {e})", command.get_program()),
        output: String::new(),
    })?;
    if !out.status.success() {
        return Err(SdkError::Tool {
            what: what.to_string(),
            output: format!(
                "{}{}",
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            ),
        });
    }
    Ok(())
}

/// Fails unless `exe --version` reports the pinned version.
fn check_version(exe: &Path) -> Result<()> {
    let out = Command::new(exe)
        .arg("--version")
        .output()
        .map_err(SdkError::io("run", exe))?;
    let text = String::from_utf8_lossy(&out.stdout);
    let version = text.split_whitespace().nth(1).unwrap_or("");
    if !out.status.success() || version != COMPONENTIZE_PY_VERSION {
        return Err(SdkError::Invalid(format!(
            "{} reports `{}`; adaptask needs componentize-py {COMPONENTIZE_PY_VERSION}",
            exe.display(),
            text.trim()
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #[test]
    fn ci_installs_the_pinned_version() {
        let ci = include_str!("../../../.ci/run");
        assert!(
            ci.contains(&format!(
                "componentize-py=={}",
                super::COMPONENTIZE_PY_VERSION
            )),
            ".ci/run must install componentize-py {}",
            super::COMPONENTIZE_PY_VERSION
        );
    }
}
