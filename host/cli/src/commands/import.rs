//! `adaptask import`: converts a MissionControl / MutRoSe flat iHTN JSON file
//! into a mission folder (see `adaptask_mission::import` for what is derived
//! and what is a default).

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use adaptask_mission::import::{ImportOptions, import};
use anyhow::Context as _;

/// Arguments of `adaptask import`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The flat iHTN JSON file (`id → {name, type, parent, agents, children, locations}`).
    pub json: PathBuf,
    /// The mission folder to create (default: `missions/<name>` next to the current directory).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Mission name (default: the JSON file's stem, `_` as `-`).
    #[arg(long)]
    pub name: Option<String>,
    /// Agents to import as robots whatever their name (comma-separated).
    #[arg(long, value_delimiter = ',')]
    pub managed: Vec<String>,
    /// Agents to import as humans / equipment whatever their name (comma-separated).
    #[arg(long, value_delimiter = ',')]
    pub not_managed: Vec<String>,
    /// Replace the files of an existing folder.
    #[arg(long)]
    pub force: bool,
}

/// Runs `adaptask import`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let text = std::fs::read_to_string(&args.json)
        .with_context(|| format!("cannot read {}", args.json.display()))?;
    let name = match &args.name {
        Some(name) => name.clone(),
        None => default_name(&args.json)?,
    };
    let options = ImportOptions {
        name: name.clone(),
        managed: args.managed.iter().cloned().collect::<BTreeSet<_>>(),
        not_managed: args.not_managed.iter().cloned().collect::<BTreeSet<_>>(),
    };
    let files = import(&text, &args.json.display().to_string(), &options)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| Path::new("missions").join(&name));
    write_folder(&out, &files, args.force)?;
    // The written folder must load and validate like any hand-written one.
    adaptask_mission::load(&out)
        .map_err(|errors| anyhow::anyhow!("{errors}"))
        .with_context(|| format!("the imported folder {} does not validate", out.display()))?;
    println!("imported {} into {}", args.json.display(), out.display());
    for file in &files {
        println!("  {}", out.join(&file.path).display());
    }
    Ok(ExitCode::SUCCESS)
}

/// `ihtn_fld.json` → `ihtn-fld`.
fn default_name(json: &Path) -> anyhow::Result<String> {
    let stem = json.file_stem().and_then(|s| s.to_str()).with_context(|| {
        format!(
            "cannot derive a mission name from {}; pass --name",
            json.display()
        )
    })?;
    Ok(stem.replace('_', "-"))
}

fn write_folder(
    out: &Path,
    files: &[adaptask_mission::import::ImportedFile],
    force: bool,
) -> anyhow::Result<()> {
    if !force && let Some(existing) = files.iter().map(|f| out.join(&f.path)).find(|p| p.exists()) {
        anyhow::bail!(
            "{} already exists; pass --force to replace it or --out to choose another folder",
            existing.display()
        );
    }
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    for file in files {
        let path = out.join(&file.path);
        std::fs::write(&path, &file.contents)
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_name_is_the_stem_with_dashes() {
        assert_eq!(
            default_name(Path::new("ref/ihtn_fld.json")).expect("has a stem"),
            "ihtn-fld"
        );
    }

    #[test]
    fn existing_files_are_not_replaced_without_force() {
        let dir = std::env::temp_dir().join(format!("adaptask-cli-import-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let files = [adaptask_mission::import::ImportedFile {
            path: "mission.yaml".into(),
            contents: "name: x\n".into(),
        }];
        write_folder(&dir, &files, false).expect("first write");
        let err = write_folder(&dir, &files, false).expect_err("exists");
        assert!(err.to_string().contains("--force"), "{err}");
        write_folder(&dir, &files, true).expect("forced");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
