//! Shortening a found path: greedy vertex removal, then random shortcuts between points of
//! the path (not only its vertices), each new edge proven free like every edge of the search.

use std::time::Instant;

use super::check::Checker;
use super::space::{distance, lerp, path_length};
use crate::kinematics::ik::numeric::SplitMix64;

/// Settings of the simplification.
#[derive(Clone, Copy, Debug)]
pub struct SimplifySettings {
    /// Random shortcut attempts.
    pub shortcuts: usize,
    /// It stops here.
    pub deadline: Instant,
}

/// Removes every vertex that the straight edge between its neighbours makes needless, from
/// the start on: from each kept vertex, the farthest later vertex it sees directly.
pub fn drop_vertices<const N: usize>(checker: &mut Checker<'_, '_, N>, path: &[[f64; N]]) -> Vec<[f64; N]> {
    let mut out = vec![path[0]];
    let mut i = 0;
    while i + 1 < path.len() {
        let mut j = path.len() - 1;
        while j > i + 1 && !checker.segment_free(&path[i], &path[j]) {
            j -= 1;
        }
        out.push(path[j]);
        i = j;
    }
    out
}

/// The point at arc length `s` \[rad\] of `path` and the index of the edge holding it.
fn point_at<const N: usize>(path: &[[f64; N]], mut s: f64) -> ([f64; N], usize) {
    for i in 0..path.len() - 1 {
        let d = distance(&path[i], &path[i + 1]);
        if s <= d || i + 2 == path.len() {
            return (lerp(&path[i], &path[i + 1], if d > 0.0 { (s / d).min(1.0) } else { 0.0 }), i);
        }
        s -= d;
    }
    (path[0], 0)
}

/// Random shortcuts: two points of the path joined straight when that edge is free (and
/// shorter), the part between them cut out.
pub fn shortcut<const N: usize>(
    checker: &mut Checker<'_, '_, N>,
    mut path: Vec<[f64; N]>,
    settings: &SimplifySettings,
    rng: &mut SplitMix64,
) -> Vec<[f64; N]> {
    for attempt in 0..settings.shortcuts {
        if path.len() < 3 || (attempt % 4 == 0 && Instant::now() >= settings.deadline) {
            break;
        }
        let length = path_length(&path);
        let (mut s1, mut s2) = (rng.next_f64() * length, rng.next_f64() * length);
        if s1 > s2 {
            std::mem::swap(&mut s1, &mut s2);
        }
        let (p1, i1) = point_at(&path, s1);
        let (p2, i2) = point_at(&path, s2);
        if i1 == i2 || distance(&p1, &p2) >= s2 - s1 - 1e-9 {
            continue;
        }
        // p1 and p2 lie on edges already proven free.
        if checker.segment_free(&p1, &p2) {
            let mut next = path[..=i1].to_vec();
            next.push(p1);
            next.push(p2);
            next.extend_from_slice(&path[i2 + 1..]);
            next.dedup_by(|a, b| distance(a, b) < 1e-9);
            path = next;
        }
    }
    path
}

/// Removes vertices where the path goes on straight (within `1e-6` rad of the line).
pub fn drop_collinear<const N: usize>(path: Vec<[f64; N]>) -> Vec<[f64; N]> {
    let mut out: Vec<[f64; N]> = Vec::with_capacity(path.len());
    for q in path {
        if out.len() >= 2 {
            let (a, b) = (out[out.len() - 2], out[out.len() - 1]);
            let through = distance(&a, &b) + distance(&b, &q) - distance(&a, &q);
            if through < 1e-9 {
                out.pop();
            }
        }
        out.push(q);
    }
    out
}
