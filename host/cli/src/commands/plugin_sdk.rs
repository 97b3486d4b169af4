//! `adaptask plugin new` and `adaptask plugin build`: the out-of-tree plugin
//! workflow of `adaptask_plugin_sdk` as commands. `new` scaffolds a Rust or
//! Python project from the embedded templates and WIT; `build` builds it,
//! runs the conformance check of `adaptask plugin check` (in a mission's
//! world with `--mission`), and publishes `<dir>/build/<name>.wasm` only
//! when that check passes; `adaptask deploy … --plugin` then puts it into a
//! running mission, or the project lives in a mission's `plugins/`.

use std::path::PathBuf;
use std::process::ExitCode;

use adaptask_plugin_host::PluginKind;
use adaptask_plugin_sdk::{BuildOptions, Lang, embedded, manifest, scaffold};

/// Arguments of `adaptask plugin new`.
#[derive(Debug, clap::Args)]
pub struct NewArgs {
    /// The plugin's name: lower-case letters, digits and dashes (e.g. `my-trigger`).
    pub name: String,
    /// The world it implements: `trigger`, `skill`, or another world of the
    /// WIT package (`adaptask wit`).
    #[arg(long)]
    pub world: String,
    /// The language of the project: rust or python.
    #[arg(long, default_value = "rust", value_parser = parse_lang)]
    pub lang: Lang,
    /// Where to create it (default: `./<name>`); must not exist or be empty.
    /// A mission's own plugins live in `<mission>/plugins/<name>`.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Python: where componentize-py is installed (default: `$ADAPTASK_TOOLS_DIR`,
    /// else the user's cache folder).
    #[arg(long, value_name = "DIR")]
    pub tools_dir: Option<PathBuf>,
}

fn parse_lang(text: &str) -> Result<Lang, String> {
    text.parse()
}

/// Arguments of `adaptask plugin build`.
#[derive(Debug, clap::Args)]
pub struct BuildArgs {
    /// The plugin project (the folder holding `adaptask.toml`).
    #[arg(default_value = ".")]
    pub dir: PathBuf,
    /// Check the component in this mission folder's world, with the params
    /// of the alternatives (or tasks) of the mission that name the plugin
    /// (as `adaptask plugin check --mission`).
    #[arg(long, value_name = "DIR")]
    pub mission: Option<PathBuf>,
    /// The scenario of `--mission` (default: the one `adaptask run` picks).
    #[arg(long, value_name = "FILE", requires = "mission")]
    pub scenario: Option<PathBuf>,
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
        "  use:    in a mission's plugins/ folder, or adaptask deploy <alternative.yaml> --plugin {}",
        out.join("build")
            .join(format!("{}.wasm", args.name))
            .display()
    );
    Ok(ExitCode::SUCCESS)
}

/// What `plugin build` asks of the conformance check.
pub struct CheckRequest {
    /// The component to check.
    pub file: PathBuf,
    /// The plugin's name (the manifest's).
    pub name: String,
    /// The world its manifest declares, if it is a trigger or skill world.
    pub world: Option<PluginKind>,
    /// `--mission`.
    pub mission: Option<PathBuf>,
    /// `--scenario`.
    pub scenario: Option<PathBuf>,
}

/// Runs `adaptask plugin build`: builds into a staging file, runs `check`
/// (the conformance check of `adaptask plugin check`) on it, and publishes
/// `build/<name>.wasm` only if it passes; otherwise no component is left
/// (an earlier one is removed too). Exit 0 exactly when a checked
/// component was published.
pub fn build(
    args: BuildArgs,
    check: impl FnOnce(CheckRequest) -> anyhow::Result<ExitCode>,
) -> anyhow::Result<ExitCode> {
    let manifest = manifest::read(&args.dir)?;
    println!(
        "building the {} plugin `{}` ({}) in {}",
        manifest.lang.name(),
        manifest.name,
        manifest.world,
        args.dir.display()
    );
    let built = adaptask_plugin_sdk::build_staged(
        &args.dir,
        &manifest,
        BuildOptions {
            tools_dir: args.tools_dir.as_deref(),
            quiet: false,
        },
    )?;
    let world = match scaffold::kind_of(&manifest.world) {
        Ok("trigger") => Some(PluginKind::Trigger),
        Ok("skill") => Some(PluginKind::Skill),
        _ => None,
    };
    let code = check(CheckRequest {
        file: built.staged().to_path_buf(),
        name: manifest.name.clone(),
        world,
        mission: args.mission,
        scenario: args.scenario,
    });
    match code {
        Ok(code) if code == ExitCode::SUCCESS => {
            let component = built.publish()?;
            println!("{}", component.display());
            Ok(code)
        }
        other => {
            built.discard();
            println!("no component was published: fix the problem above and build again");
            other.map(|_| ExitCode::FAILURE)
        }
    }
}
