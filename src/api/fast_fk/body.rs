//! A response body made of ready parts, sent one frame each with their total as Content-Length
//! (large batch answers are serialised in parallel parts; this avoids copying them into one), and
//! a small pool of the buffers those parts are written into.
//!
//! A batch of 10,000 poses is about 5 MB of JSON. Written into fresh allocations, each of its
//! pages is faulted in and its cache lines fetched before they are written; a buffer taken back
//! from the pool after its answer was sent is mapped already and often still in cache.

use std::collections::VecDeque;
use std::convert::Infallible;
use std::pin::Pin;
use std::sync::Mutex;
use std::task::{Context, Poll};

use axum::body::Bytes;
use http_body::{Frame, SizeHint};

/// Parts of a body, in order.
#[derive(Debug, Default)]
pub struct Parts {
    parts: VecDeque<Bytes>,
    remaining: u64,
}

impl Parts {
    /// A body of `parts` concatenated.
    pub fn new(parts: Vec<Bytes>) -> Self {
        let remaining = parts.iter().map(|p| p.len() as u64).sum();
        Self { parts: parts.into_iter().filter(|p| !p.is_empty()).collect(), remaining }
    }
}

impl http_body::Body for Parts {
    type Data = Bytes;
    type Error = Infallible;

    fn poll_frame(
        mut self: Pin<&mut Self>,
        _cx: &mut Context<'_>,
    ) -> Poll<Option<Result<Frame<Bytes>, Infallible>>> {
        match self.parts.pop_front() {
            Some(p) => {
                self.remaining -= p.len() as u64;
                Poll::Ready(Some(Ok(Frame::data(p))))
            }
            None => Poll::Ready(None),
        }
    }

    fn is_end_stream(&self) -> bool {
        self.parts.is_empty()
    }

    fn size_hint(&self) -> SizeHint {
        SizeHint::with_exact(self.remaining)
    }
}

/// Buffers kept for reuse at the most (8 to 16 MiB in all).
const POOLED_BUFFERS: usize = 32;

/// The capacity of a new pooled buffer, in bytes; buffers that grew to at most twice it are kept
/// for reuse too, larger ones are freed.
pub const POOLED_CAPACITY: usize = 256 * 1024;

static POOL: Mutex<Vec<Vec<u8>>> = Mutex::new(Vec::new());

/// An empty buffer of at least `capacity` bytes: the one returned to the pool last (the most
/// likely to be in cache) when it is large enough, else a new one.
pub fn pooled_buffer(capacity: usize) -> Vec<u8> {
    if capacity <= POOLED_CAPACITY {
        let reused = POOL.lock().map(|mut pool| pool.pop()).unwrap_or(None);
        if let Some(mut buf) = reused {
            buf.clear();
            buf.reserve(capacity);
            return buf;
        }
        return Vec::with_capacity(POOLED_CAPACITY);
    }
    Vec::with_capacity(capacity)
}

/// A part of a body that gives its buffer back to the pool when the part has been sent.
#[derive(Debug)]
struct PooledPart(Vec<u8>);

impl AsRef<[u8]> for PooledPart {
    fn as_ref(&self) -> &[u8] {
        &self.0
    }
}

impl Drop for PooledPart {
    fn drop(&mut self) {
        let buf = std::mem::take(&mut self.0);
        if buf.capacity() < POOLED_CAPACITY || buf.capacity() > 2 * POOLED_CAPACITY {
            return;
        }
        if let Ok(mut pool) = POOL.lock() {
            if pool.len() < POOLED_BUFFERS {
                pool.push(buf);
            }
        }
    }
}

/// `buf` as a body part; its allocation goes back to the pool once the part is dropped.
pub fn pooled_part(buf: Vec<u8>) -> Bytes {
    Bytes::from_owner(PooledPart(buf))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn parts_concatenate_with_an_exact_size() {
        let body = Parts::new(vec![Bytes::from_static(b"ab"), Bytes::new(), Bytes::from_static(b"cde")]);
        assert_eq!(http_body::Body::size_hint(&body).exact(), Some(5));
        let all = axum::body::to_bytes(axum::body::Body::new(body), 100).await.unwrap();
        assert_eq!(&all[..], b"abcde");
    }

    #[test]
    fn pooled_buffers_come_back_for_reuse() {
        let mut buf = pooled_buffer(1000);
        assert!(buf.is_empty() && buf.capacity() >= 1000);
        buf.extend_from_slice(b"part");
        let ptr = buf.as_ptr();
        let part = pooled_part(buf);
        assert_eq!(&part[..], b"part");
        drop(part);
        // Other tests may take buffers at the same time: look for this one among a few.
        let taken: Vec<Vec<u8>> = (0..POOLED_BUFFERS).map(|_| pooled_buffer(10)).collect();
        assert!(taken.iter().any(|b| b.as_ptr() == ptr && b.is_empty()), "the buffer is reused");
        // A large buffer is neither taken from nor given to the pool.
        let big = pooled_buffer(4 * POOLED_CAPACITY);
        assert!(big.capacity() >= 4 * POOLED_CAPACITY);
        drop(pooled_part(big));
        assert!(POOL.lock().unwrap().iter().all(|b| b.capacity() <= 2 * POOLED_CAPACITY));
    }
}
