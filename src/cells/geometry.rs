//! The plane geometry the cell table is built with (`cells.rs`): where a
//! horizontal line cuts a triangle, and the distances between the table's
//! rectangles and the grid's boundary edges, for the outside candidates.

/// The boundary edges that can hold the nearest boundary point of any
/// point of the rectangle (corners counter-clockwise from the lower left):
/// those whose least distance to the rectangle is within the least of the
/// edges' greatest distances (distance to an edge is convex, so its
/// greatest value over the rectangle is at a corner). Squared distances
/// throughout. Any polygon will do, convex or not.
///
/// Only the edges `among` are considered: all of them, or those of a
/// rectangle that holds this one (the nearest edge of any of its points is
/// among them, and the bound over fewer edges is only larger).
pub(super) fn outside_candidates(boundary: &[(f64, f64)], among: &[u8], corners: &[(f64, f64); 4]) -> Vec<u8> {
    let n = boundary.len();
    let edge = |k: usize| (boundary[k], boundary[(k + 1) % n]);
    let among = among.iter().map(|&k| k as usize);
    let bound = among
        .clone()
        .map(|k| corners.iter().map(|&p| point_segment2(p, edge(k))).fold(0.0, f64::max))
        .fold(f64::INFINITY, f64::min)
        * (1.0 + 1e-9);
    among
        .filter(|&k| {
            let (a, b) = edge(k);
            let near = if segment_meets_rectangle(a, b, corners) {
                0.0
            } else {
                corners
                    .iter()
                    .map(|&p| point_segment2(p, (a, b)))
                    .chain([a, b].iter().map(|&q| point_rectangle2(q, corners)))
                    .fold(f64::INFINITY, f64::min)
            };
            near <= bound
        })
        .map(|k| k as u8)
        .collect()
}

/// Whether the segment from a to b meets the rectangle (Liang-Barsky clip).
fn segment_meets_rectangle(a: (f64, f64), b: (f64, f64), corners: &[(f64, f64); 4]) -> bool {
    let (lo, hi) = (corners[0], corners[2]);
    let (du, dv) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-du, a.0 - lo.0), (du, hi.0 - a.0), (-dv, a.1 - lo.1), (dv, hi.1 - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return false;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    t0 <= t1
}

fn point_segment2(p: (f64, f64), (a, b): ((f64, f64), (f64, f64))) -> f64 {
    let (eu, ev) = (b.0 - a.0, b.1 - a.1);
    let s = (((p.0 - a.0) * eu + (p.1 - a.1) * ev) / (eu * eu + ev * ev)).clamp(0.0, 1.0);
    let (du, dv) = (p.0 - a.0 - s * eu, p.1 - a.1 - s * ev);
    du * du + dv * dv
}

/// Squared distance from q to the rectangle (zero inside it).
fn point_rectangle2(q: (f64, f64), corners: &[(f64, f64); 4]) -> f64 {
    let (lo, hi) = (corners[0], corners[2]);
    let du = (lo.0 - q.0).max(q.0 - hi.0).max(0.0);
    let dv = (lo.1 - q.1).max(q.1 - hi.1).max(0.0);
    du * du + dv * dv
}

/// du/dv of each edge of a triangle, from corner k to k + 1 (unused where
/// the edge is horizontal).
pub(super) fn slopes(t: &[(f64, f64); 3]) -> [f64; 3] {
    std::array::from_fn(|k| {
        let (a, b) = (t[k], t[(k + 1) % 3]);
        // No division by zero (a caller may trap it): 0 for a horizontal edge.
        if b.1 == a.1 { 0.0 } else { (b.0 - a.0) / (b.1 - a.1) }
    })
}

/// The u-interval where the horizontal line v = c cuts the triangle, if it does.
/// `slopes[k]` is du/dv of the edge from corner k to k + 1 (see [`slopes`]).
pub(super) fn section(t: &[(f64, f64); 3], slopes: &[f64; 3], c: f64) -> Option<(f64, f64)> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for k in 0..3 {
        let (a, b) = (t[k], t[(k + 1) % 3]);
        if (a.1 - c) * (b.1 - c) <= 0.0 {
            let u = if a.1 == b.1 { a.0.min(b.0) } else { a.0 + (c - a.1) * slopes[k] };
            let w = if a.1 == b.1 { a.0.max(b.0) } else { u };
            lo = lo.min(u);
            hi = hi.max(w);
        }
    }
    (lo <= hi).then_some((lo, hi))
}
