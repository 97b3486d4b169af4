//! What the Table 1 and Table 2 runs share before their workers start: the
//! plugin cache directory and the number of workers; [`map`], jobs on
//! every core.

use std::path::PathBuf;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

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

/// `job(0)`, …, `job(jobs - 1)` on `workers` threads (`None`: one per
/// core), results in job order; on failure, the error of the first job
/// (by index) that failed. Jobs are taken in index order and no new one is
/// started once one has failed.
pub(crate) fn map<T: Send, E: Send>(
    workers: Option<usize>,
    jobs: usize,
    job: impl Fn(usize) -> Result<T, E> + Sync,
) -> Result<Vec<T>, E> {
    let next = AtomicUsize::new(0);
    let failed = AtomicBool::new(false);
    let done: Mutex<Vec<(usize, Result<T, E>)>> = Mutex::new(Vec::with_capacity(jobs));
    std::thread::scope(|scope| {
        for _ in 0..count(workers, jobs) {
            scope.spawn(|| {
                let mut mine = Vec::new();
                while !failed.load(Ordering::Relaxed) {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= jobs {
                        break;
                    }
                    let result = job(i);
                    if result.is_err() {
                        failed.store(true, Ordering::Relaxed);
                    }
                    mine.push((i, result));
                }
                if let Ok(mut all) = done.lock() {
                    all.extend(mine);
                }
            });
        }
    });
    let mut all = done
        .into_inner()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    all.sort_by_key(|(i, _)| *i);
    all.into_iter().map(|(_, r)| r).collect()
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
    fn map_keeps_the_job_order_and_reports_the_first_failure() {
        let squares = map(Some(3), 50, |i| Ok::<_, String>(i * i)).expect("all succeed");
        assert_eq!(squares, (0..50).map(|i| i * i).collect::<Vec<_>>());
        let err =
            map(Some(2), 50, |i| if i % 7 == 3 { Err(i) } else { Ok(i) }).expect_err("some fail");
        assert_eq!(err, 3);
        assert_eq!(map(None, 0, Ok::<_, ()>), Ok(Vec::new()));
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
