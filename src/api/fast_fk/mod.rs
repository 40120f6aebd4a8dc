//! The FK fast path, fenced: a reader for large batches of plain joint arrays and for the plain
//! single request `{"joints": [7 numbers]}` ([`batch_body`]), a writer of pose JSON
//! ([`json_out`]) and a response body of ready parts with a buffer pool ([`body`]).
//!
//! Why it exists: a batch of 10,000 configurations is about 1 MB in and 5 MB out, and serde's
//! general number, sequence and map machinery costs more than the kinematics itself (see the
//! README's stage benchmark). Only `/fk` uses it, and only for what it recognises; everything
//! else falls back to serde, so every error, pointer and message is the general path's. That it
//! reads exactly what serde reads is the property test `tests/prop_parsing.rs`
//! (`the_batch_reader_reads_bodies_as_serde_does`, `the_single_reader_reads_bodies_as_serde_does`),
//! and that it writes exactly what serde writes is the unit tests of [`json_out`] and `tests/fk_fast_path.rs`.

pub mod batch_body;
pub mod body;
pub mod json_out;
