//! The out-of-tree plugin workflow: `adaptask plugin new` scaffolds a Rust
//! or Python project from the embedded templates and WIT, `adaptask plugin
//! build` builds it into `<dir>/build/<name>.wasm` and runs the conformance
//! check (`adaptask plugin check`); `adaptask deploy … --plugin` then puts it
//! into a running mission.
//!
//! # Layout
//!
//! - [`embedded`] — the WIT package and the templates the binary carries.
//! - `manifest` — `adaptask.toml`: name, world, language.
//! - `scaffold` — `plugin new`.
//! - `compile` — `plugin build`: cargo or componentize-py.
//! - [`python`] — componentize-py at its pinned version, installed once.

mod compile;
pub mod embedded;
mod manifest;
pub mod python;
mod scaffold;

use std::path::PathBuf;
use std::process::ExitCode;

use adaptask_plugin_host::PluginKind;

pub use manifest::Lang;

/// Arguments of `adaptask plugin new`.
#[derive(Debug, clap::Args)]
pub struct NewArgs {
    /// The plugin's name: lower-case letters, digits and dashes (e.g. `my-trigger`).
    pub name: String,
    /// The world it implements: `trigger`, `skill`, or another world of the
    /// WIT package (`adaptask wit`).
    #[arg(long)]
    pub world: String,
    /// The language of the project.
    #[arg(long, value_enum, default_value = "rust")]
    pub lang: Lang,
    /// Where to create it (default: `./<name>`); must not exist or be empty.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Python: where componentize-py is installed (default: `$ADAPTASK_TOOLS_DIR`,
    /// else the user's cache folder).
    #[arg(long, value_name = "DIR")]
    pub tools_dir: Option<PathBuf>,
}

/// Arguments of `adaptask plugin build`.
#[derive(Debug, clap::Args)]
pub struct BuildArgs {
    /// The plugin project (the folder holding `adaptask.toml`).
    #[arg(default_value = ".")]
    pub dir: PathBuf,
    /// Python: where componentize-py is installed (default: `$ADAPTASK_TOOLS_DIR`,
    /// else the user's cache folder).
    #[arg(long, value_name = "DIR")]
    pub tools_dir: Option<PathBuf>,
}

/// Runs `adaptask plugin new`.
pub fn new(args: NewArgs) -> anyhow::Result<ExitCode> {
    let out = args.out.unwrap_or_else(|| PathBuf::from(&args.name));
    let edit = scaffold::scaffold(
        &args.name,
        &args.world,
        args.lang,
        &out,
        args.tools_dir.as_deref(),
    )?;
    println!(
        "created the {} {} plugin `{}` in {} ({})",
        args.lang.name(),
        args.world,
        args.name,
        out.display(),
        embedded::package()
    );
    println!("  edit:   {}", edit.display());
    println!("  build:  adaptask plugin build {}", out.display());
    println!(
        "  deploy: adaptask deploy <alternative.yaml> --plugin {}",
        out.join("build")
            .join(format!("{}.wasm", args.name))
            .display()
    );
    Ok(ExitCode::SUCCESS)
}

/// Runs `adaptask plugin build`: builds, then `check(component, world)` — the
/// conformance check of `adaptask plugin check` — and, if it passes, prints
/// the component's path.
pub fn build(
    args: BuildArgs,
    check: impl FnOnce(PathBuf, Option<PluginKind>) -> anyhow::Result<ExitCode>,
) -> anyhow::Result<ExitCode> {
    let manifest = manifest::read(&args.dir)?;
    println!(
        "building the {} plugin `{}` ({}) in {}",
        manifest.lang.name(),
        manifest.name,
        manifest.world,
        args.dir.display()
    );
    let component = compile::build(&args.dir, &manifest, args.tools_dir.as_deref())?;
    let kind = manifest.world.parse::<PluginKind>().ok();
    let code = check(component.clone(), kind)?;
    if code == ExitCode::SUCCESS {
        println!("{}", component.display());
    }
    Ok(code)
}

/// Builds the plugin project in `dir` (no check); the component's path.
pub fn build_project(
    dir: &std::path::Path,
    tools_dir: Option<&std::path::Path>,
) -> anyhow::Result<PathBuf> {
    let manifest = manifest::read(dir)?;
    compile::build(dir, &manifest, tools_dir)
}
