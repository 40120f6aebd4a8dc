//! A static bounding-volume tree of axis-aligned boxes (median split on the longest axis), for
//! the convex pieces of a link fixed to the base. Built once; queried without allocation
//! (a fixed stack of 64 entries, far deeper than a tree of a few hundred leaves needs).

/// One node: a box, and either two children or one leaf item.
#[derive(Clone, Copy, Debug)]
struct Node {
    min: [f64; 3],
    max: [f64; 3],
    /// Leaf: the item; inner node: `u32::MAX`.
    item: u32,
    /// Inner node: index of the second child (the first follows the node).
    right: u32,
}

/// A static tree over items with boxes.
#[derive(Clone, Debug)]
pub struct Bvh {
    nodes: Vec<Node>,
}

/// The squared distance between two boxes (0 when they overlap) \[m²\].
#[inline(always)]
pub fn box_distance_sq(amin: &[f64; 3], amax: &[f64; 3], bmin: &[f64; 3], bmax: &[f64; 3]) -> f64 {
    let mut s = 0.0;
    for i in 0..3 {
        let g = (bmin[i] - amax[i]).max(amin[i] - bmax[i]).max(0.0);
        s += g * g;
    }
    s
}

impl Bvh {
    /// Builds the tree over `(item, box min, box max)`.
    pub fn build(items: impl IntoIterator<Item = (u32, [f64; 3], [f64; 3])>) -> Bvh {
        let mut items: Vec<_> = items.into_iter().collect();
        let mut nodes = Vec::with_capacity(2 * items.len());
        if !items.is_empty() {
            Self::split(&mut items, &mut nodes);
        }
        Bvh { nodes }
    }

    fn split(items: &mut [(u32, [f64; 3], [f64; 3])], nodes: &mut Vec<Node>) {
        let mut min = [f64::INFINITY; 3];
        let mut max = [f64::NEG_INFINITY; 3];
        for (_, lo, hi) in items.iter() {
            for i in 0..3 {
                min[i] = min[i].min(lo[i]);
                max[i] = max[i].max(hi[i]);
            }
        }
        let at = nodes.len();
        if items.len() == 1 {
            nodes.push(Node { min, max, item: items[0].0, right: 0 });
            return;
        }
        nodes.push(Node { min, max, item: u32::MAX, right: 0 });
        let axis = (0..3).max_by(|&a, &b| (max[a] - min[a]).total_cmp(&(max[b] - min[b]))).unwrap_or(0);
        items.sort_by(|a, b| (a.1[axis] + a.2[axis]).total_cmp(&(b.1[axis] + b.2[axis])));
        let mid = items.len() / 2;
        let (l, r) = items.split_at_mut(mid);
        Self::split(l, nodes);
        nodes[at].right = nodes.len() as u32;
        Self::split(r, nodes);
    }

    /// Calls `visit(item)` for every item whose box is within `margin` of the query box, until
    /// `visit` returns `true` (then returns `true`).
    #[inline]
    pub fn query(
        &self,
        min: &[f64; 3],
        max: &[f64; 3],
        margin: f64,
        mut visit: impl FnMut(u32) -> bool,
    ) -> bool {
        if self.nodes.is_empty() {
            return false;
        }
        let m2 = margin.max(0.0).powi(2);
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let at = stack[top] as usize;
            let n = &self.nodes[at];
            let d2 = box_distance_sq(&n.min, &n.max, min, max);
            if d2 > m2 || (margin <= 0.0 && d2 > 0.0) {
                continue;
            }
            if n.item != u32::MAX {
                if visit(n.item) {
                    return true;
                }
            } else if top + 2 <= stack.len() {
                stack[top] = n.right;
                stack[top + 1] = at as u32 + 1;
                top += 2;
            }
        }
        false
    }

    /// Best-first search: visits the items whose box is within `cutoff` of the query box
    /// (overlapping it when `cutoff <= 0`), the nearer child of each node first; `visit(item,
    /// cutoff)` returns the cutoff from then on (the distance it found, when smaller, so farther
    /// boxes are skipped; a negative value ends the search). Returns the last cutoff.
    #[inline]
    pub fn nearest(
        &self,
        min: &[f64; 3],
        max: &[f64; 3],
        mut cutoff: f64,
        mut visit: impl FnMut(u32, f64) -> f64,
    ) -> f64 {
        if self.nodes.is_empty() {
            return cutoff;
        }
        let within = |d2: f64, cutoff: f64| {
            if cutoff <= 0.0 { d2 == 0.0 && cutoff == 0.0 } else { d2 <= cutoff * cutoff }
        };
        let mut stack = [(0u32, 0.0f64); 64];
        let mut top = 0;
        let d2 = box_distance_sq(&self.nodes[0].min, &self.nodes[0].max, min, max);
        if within(d2, cutoff) {
            stack[0] = (0, d2);
            top = 1;
        }
        while top > 0 {
            top -= 1;
            let (at, d2) = stack[top];
            if !within(d2, cutoff) {
                continue;
            }
            let n = &self.nodes[at as usize];
            if n.item != u32::MAX {
                cutoff = visit(n.item, cutoff);
                if cutoff < 0.0 {
                    return cutoff;
                }
                continue;
            }
            let (l, r) = (at + 1, n.right);
            let dl = box_distance_sq(&self.nodes[l as usize].min, &self.nodes[l as usize].max, min, max);
            let dr = box_distance_sq(&self.nodes[r as usize].min, &self.nodes[r as usize].max, min, max);
            // The farther child below the nearer one on the stack.
            let (near, far) = if dl <= dr { ((l, dl), (r, dr)) } else { ((r, dr), (l, dl)) };
            if top + 2 <= stack.len() {
                if within(far.1, cutoff) {
                    stack[top] = far;
                    top += 1;
                }
                if within(near.1, cutoff) {
                    stack[top] = near;
                    top += 1;
                }
            }
        }
        cutoff
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_exactly_the_boxes_within_the_margin() {
        let items: Vec<_> = (0..50)
            .map(|i| {
                let x = i as f64 * 0.1;
                (i, [x, 0.0, 0.0], [x + 0.05, 0.05, 0.05])
            })
            .collect();
        let t = Bvh::build(items.clone());
        for (q, margin) in [(0.52, 0.0), (1.0, 0.2), (7.0, 0.1), (2.03, 0.01)] {
            let (qmin, qmax) = ([q, 0.0, 0.0], [q + 0.01, 0.01, 0.01]);
            let mut got = Vec::new();
            t.query(&qmin, &qmax, margin, |i| {
                got.push(i);
                false
            });
            got.sort();
            let want: Vec<u32> = items
                .iter()
                .filter(|(_, lo, hi)| {
                    let d2 = box_distance_sq(lo, hi, &qmin, &qmax);
                    d2 <= margin * margin && (margin > 0.0 || d2 == 0.0)
                })
                .map(|(i, _, _)| *i)
                .collect();
            assert_eq!(got, want, "{q} {margin}");
        }
    }

    #[test]
    fn nearest_finds_the_nearest_box_and_prunes_by_the_shrinking_cutoff() {
        let items: Vec<_> = (0..200)
            .map(|i| {
                let f = i as f64;
                let c = [(f * 0.37).sin(), (f * 0.71).cos(), (f * 0.13).sin() * 2.0];
                (i, c, c.map(|v| v + 0.01))
            })
            .collect();
        let t = Bvh::build(items.clone());
        for q in [[0.0, 0.0, 0.0], [0.5, -0.2, 1.0], [3.0, 3.0, 3.0]] {
            let dist = |i: u32| box_distance_sq(&items[i as usize].1, &items[i as usize].2, &q, &q).sqrt();
            let want = (0..200).map(dist).fold(f64::INFINITY, f64::min);
            let mut visits = 0;
            let got = t.nearest(&q, &q, f64::INFINITY, |i, c| {
                visits += 1;
                dist(i).min(c)
            });
            assert_eq!(got, want);
            assert!(visits < 60, "{visits} visits of 200");
            // Nothing within a cutoff below the nearest distance is visited.
            let mut none = true;
            t.nearest(&q, &q, 0.5 * want, |_, c| {
                none = false;
                c
            });
            assert!(none || want == 0.0);
        }
    }
}
