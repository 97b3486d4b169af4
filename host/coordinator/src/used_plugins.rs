//! Which plugins the mission uses: what `adaptask status` lists (every
//! plugin of the catalog with `--all`). The skills of `skills.yaml` that
//! tasks of the mission and of its alternatives run, the triggers of the
//! alternatives (and the skills they list), so also those of alternatives
//! deployed since the start, plus every plugin given with a deploy whose
//! newest version that deploy brought. A retracted alternative's plugins
//! are no longer used, unless a deploy gave them.

use std::collections::BTreeSet;

use adaptask_mission::MissionFolder;
use adaptask_mission::model::{Task, TaskKind};

use crate::catalog::CatalogEntry;
use crate::coordinator::Coordinator;

impl Coordinator {
    /// The names of the plugins the mission uses now.
    pub fn used_plugins(&self) -> BTreeSet<String> {
        let folder = self.folder();
        let mut names = BTreeSet::new();
        skill_plugins(folder, &folder.mission.root, &mut names);
        for alt in &folder.alternatives {
            skill_plugins(folder, &alt.root, &mut names);
            names.insert(alt.trigger.plugin.clone());
            names.extend(
                alt.trigger
                    .skills
                    .iter()
                    .filter_map(|s| folder.skills.get(s))
                    .map(|d| d.plugin.clone()),
            );
        }
        names.extend(self.deployed_plugins.iter().cloned());
        names
    }

    /// The newest catalog version of every plugin the mission uses, by name.
    pub(crate) fn used_catalog(&self) -> Vec<CatalogEntry> {
        let used = self.used_plugins();
        self.catalog
            .latest_all()
            .filter(|e| used.contains(&e.name))
            .cloned()
            .collect()
    }
}

/// Adds the plugin of every skill that a task of `root`'s tree runs.
fn skill_plugins(folder: &MissionFolder, root: &Task, names: &mut BTreeSet<String>) {
    root.walk(&mut |t| {
        if let TaskKind::Concrete {
            skill: Some(skill), ..
        } = &t.kind
            && let Some(descriptor) = folder.skills.get(skill)
        {
            names.insert(descriptor.plugin.clone());
        }
    });
}
