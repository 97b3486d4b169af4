//! What the Table 1 and Table 2 runs share before their workers start: the
//! plugin cache directory and the number of workers.

use std::path::PathBuf;

use tempfile::TempDir;

use crate::error::ExperimentError;

/// The plugin cache directory: `given`, or a fresh temporary one (returned
/// too, so that it lives as long as the caller holds it).
pub(crate) fn cache_dir(
    given: Option<&PathBuf>,
) -> Result<(PathBuf, Option<TempDir>), ExperimentError> {
    if let Some(dir) = given {
        return Ok((dir.clone(), None));
    }
    let temp = tempfile::tempdir().map_err(|e| ExperimentError::Io {
        path: std::env::temp_dir(),
        reason: e.to_string(),
    })?;
    Ok((temp.path().to_path_buf(), Some(temp)))
}

/// `asked` workers, else one per core; at least 1, at most one per job.
pub(crate) fn count(asked: Option<usize>, jobs: usize) -> usize {
    asked
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .clamp(1, jobs.max(1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn workers_are_at_least_one_and_at_most_one_per_job() {
        assert_eq!(count(Some(8), 3), 3);
        assert_eq!(count(Some(0), 3), 1);
        assert_eq!(count(Some(2), 0), 1);
        assert_eq!(count(Some(2), 5), 2);
    }

    #[test]
    fn a_given_cache_dir_is_kept_and_none_makes_a_temporary_one() {
        let given = PathBuf::from("/some/cache");
        let (dir, temp) = cache_dir(Some(&given)).expect("given");
        assert_eq!(dir, given);
        assert!(temp.is_none());
        let (dir, temp) = cache_dir(None).expect("temporary");
        assert!(dir.is_dir());
        assert_eq!(temp.expect("held").path(), dir);
    }
}
