//! What the endpoints taking one problem or a batch share once the request is validated:
//! computing the problems (a large batch off the async workers) and telling the single answer
//! from the batch's.

use super::error::ApiError;
use super::run_blocking;

/// Batches at least this large are computed on the blocking pool.
pub const BLOCKING_BATCH: usize = 64;

/// Runs `compute` for `n` problems: in place for fewer than [`BLOCKING_BATCH`], else on the
/// blocking pool.
pub async fn compute_problems<T, F>(n: usize, compute: F) -> Result<T, ApiError>
where
    F: FnOnce() -> T + Send + 'static,
    T: Send + 'static,
{
    if n >= BLOCKING_BATCH { run_blocking(compute).await } else { Ok(compute()) }
}

/// The results of a request: the one result of a single problem, or a batch's, in order.
#[derive(Debug)]
pub enum Answers<T> {
    /// The request gave one problem.
    Single(T),
    /// The request gave a batch.
    Batch(Vec<T>),
}

impl<T> Answers<T> {
    /// Sorts `results` by the request's form; the single problem's result is the
    /// last (and only) one.
    pub fn new(is_batch: bool, mut results: Vec<T>) -> Result<Self, ApiError> {
        if is_batch {
            Ok(Self::Batch(results))
        } else {
            results.pop().map(Self::Single).ok_or_else(ApiError::internal)
        }
    }
}
