//! The robot's knowledge base: facts it was sent, and what its skills write.

use std::collections::BTreeMap;
use std::sync::{PoisonError, RwLock};

use adaptask_plugin_host::services::Knowledge;

/// Key → value facts (e.g. `inpatient.mobility` = `bedridden`).
#[derive(Debug, Default)]
pub(crate) struct KnowledgeBase {
    facts: RwLock<BTreeMap<String, String>>,
}

impl KnowledgeBase {
    /// Replaces every fact.
    pub(crate) fn reset(&self, facts: BTreeMap<String, String>) {
        *self.facts.write().unwrap_or_else(PoisonError::into_inner) = facts;
    }
}

impl Knowledge for KnowledgeBase {
    fn get(&self, key: &str) -> Option<String> {
        self.facts
            .read()
            .unwrap_or_else(PoisonError::into_inner)
            .get(key)
            .cloned()
    }

    fn set(&self, key: &str, value: &str) {
        self.facts
            .write()
            .unwrap_or_else(PoisonError::into_inner)
            .insert(key.to_string(), value.to_string());
    }
}
