//! Labels placed where they overlap no other label, no marker, no line
//! that must stay readable (the boundary, the fold, a track) and stay in
//! the frame; and the check that says which ones still do. In pixels of
//! the picture, y down.

use plotters::style::RGBColor;

use super::text;

/// x0, y0, x1, y1.
pub type Rect = (f64, f64, f64, f64);
pub type Point = (f64, f64);

/// A label to place beside a point, clear of its marker's radius.
pub struct Label {
    pub text: String,
    pub at: Point,
    pub gap: f64,
    pub colour: RGBColor,
    pub size: f64,
}

/// A placed label: where to draw it (the top-left of its line) and its ink.
#[derive(Clone)]
pub struct Placed {
    pub text: String,
    pub origin: (i32, i32),
    pub ink: Rect,
    pub colour: RGBColor,
    pub size: f64,
    /// The point it names.
    pub at: Point,
}

/// What labels must keep clear of.
#[derive(Default)]
pub struct Scene {
    /// Markers and boxes (the legend), by name.
    pub boxes: Vec<(String, Rect)>,
    /// Lines by name, with their half width.
    pub lines: Vec<(String, Point, Point, f64)>,
    /// Lines a label had better not cross, but may (the triangles' edges).
    pub thin: Vec<(Point, Point)>,
    /// The plotting area: labels stay inside.
    pub frame: Rect,
}

fn meets(a: Rect, b: Rect) -> bool {
    a.0 < b.2 && b.0 < a.2 && a.1 < b.3 && b.1 < a.3
}

fn grow(r: Rect, d: f64) -> Rect {
    (r.0 - d, r.1 - d, r.2 + d, r.3 + d)
}

/// Whether the segment crosses the rectangle (Liang-Barsky clipping).
pub fn crosses(r: Rect, a: Point, b: Point) -> bool {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0f64, 1f64);
    for (p, q) in [(-dx, a.0 - r.0), (dx, r.2 - a.0), (-dy, a.1 - r.1), (dy, r.3 - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return false;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            if t0 > t1 {
                return false;
            }
        }
    }
    true
}

/// What the ink box `r` runs into, by name: labels placed so far, markers,
/// lines, the frame's edge.
fn conflicts(r: Rect, placed: &[Placed], scene: &Scene) -> Vec<String> {
    let mut out = Vec::new();
    for p in placed {
        if meets(grow(r, 3.0), p.ink) {
            out.push(format!("the label '{}'", p.text));
        }
    }
    for (name, b) in &scene.boxes {
        if meets(r, *b) {
            out.push(name.clone());
        }
    }
    for (name, a, b, half) in &scene.lines {
        if crosses(grow(r, *half + 0.5), *a, *b) && !out.contains(name) {
            out.push(name.clone());
        }
    }
    let f = scene.frame;
    if r.0 < f.0 || r.1 < f.1 || r.2 > f.2 || r.3 > f.3 {
        out.push("the edge of the map".into());
    }
    out
}

/// Places the labels; those that could not be placed clear are placed
/// first in another round (a few rounds at most). Returned in the order given.
pub fn place(labels: Vec<Label>, scene: &Scene) -> Vec<Placed> {
    let mut order: Vec<usize> = (0..labels.len()).collect();
    let mut placed = place_in(&labels, &order, scene);
    for _ in 0..4 {
        let stuck: Vec<usize> = (0..placed.len()).filter(|&k| !conflicts(placed[k].ink, &others(&placed, k), scene).is_empty()).map(|k| order[k]).collect();
        if stuck.is_empty() {
            break;
        }
        order.retain(|k| !stuck.contains(k));
        order.splice(0..0, stuck);
        placed = place_in(&labels, &order, scene);
    }
    let mut back: Vec<(usize, Placed)> = order.into_iter().zip(placed).collect();
    back.sort_by_key(|p| p.0);
    back.into_iter().map(|p| p.1).collect()
}

/// The placed labels but the k-th.
fn others(placed: &[Placed], k: usize) -> Vec<Placed> {
    placed.iter().enumerate().filter(|(j, _)| *j != k).map(|(_, p)| p.clone()).collect()
}

/// Places each label in turn, in this order, at the best of 16 directions
/// and 5 distances around its point: no conflict first, then the fewest
/// thin lines crossed, then the nearest.
fn place_in(labels: &[Label], order: &[usize], scene: &Scene) -> Vec<Placed> {
    let mut placed: Vec<Placed> = Vec::new();
    for l in order.iter().map(|&k| &labels[k]) {
        let Some(ink) = text::ink(&l.text, l.size) else { continue };
        let (w, h) = (ink.2 - ink.0, ink.3 - ink.1);
        let mut best: Option<(f64, Rect)> = None;
        for (di, extra) in [2.0, 4.0, 7.0, 11.0, 16.0].into_iter().enumerate() {
            let d = l.gap + extra;
            for k in 0..16 {
                // Every 22.5 degrees from east, counter-clockwise (y is down):
                // the box beside the point, its nearest side d away.
                let t = std::f64::consts::PI / 8.0 * f64::from(k);
                let (ux, uy) = (t.cos(), -t.sin());
                let m = ux.abs().max(uy.abs());
                let (cx, cy) = (l.at.0 + ux * d + ux / m * w / 2.0, l.at.1 + uy * d + uy / m * h / 2.0);
                // Where the ink will be: the origin is drawn on a whole pixel.
                let origin = ((cx - w / 2.0 - ink.0).round(), (cy - h / 2.0 - ink.1).round());
                let r = (origin.0 + ink.0, origin.1 + ink.1, origin.0 + ink.2, origin.1 + ink.3);
                let hard = conflicts(r, &placed, scene).len() as f64;
                let thin = scene.thin.iter().filter(|(a, b)| crosses(r, *a, *b)).count() as f64;
                // Prefer near, then the four diagonals and the sides (a
                // label reads as its point's when at a corner of it).
                let side = if k % 2 == 0 { 0.0 } else { 0.3 };
                let score = 100.0 * hard + 1.5 * thin + di as f64 + side + 0.01 * f64::from(k);
                if best.is_none_or(|(s, _)| score < s) {
                    best = Some((score, r));
                }
            }
        }
        let (_, r) = best.expect("candidates");
        let origin = ((r.0 - ink.0).round() as i32, (r.1 - ink.1).round() as i32);
        placed.push(Placed { text: l.text.clone(), origin, ink: r, colour: l.colour, size: l.size, at: l.at });
    }
    placed
}

/// Every overlap left, as "label '18' overlaps the boundary".
pub fn overlaps(placed: &[Placed], scene: &Scene) -> Vec<String> {
    let mut out = Vec::new();
    for (k, p) in placed.iter().enumerate() {
        // Each pair of labels once.
        for c in conflicts(p.ink, &placed[..k], scene) {
            out.push(format!("label '{}' overlaps {c}", p.text));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_and_boxes() {
        let r = (0.0, 0.0, 10.0, 10.0);
        assert!(crosses(r, (-5.0, 5.0), (15.0, 5.0)));
        assert!(crosses(r, (5.0, 5.0), (6.0, 6.0)), "inside");
        assert!(!crosses(r, (-5.0, -1.0), (15.0, -1.0)));
        assert!(!crosses(r, (11.0, -5.0), (20.0, 5.0)));
        assert!(crosses(r, (-1.0, 5.0), (5.0, -1.0)), "cuts a corner");
        let scene = Scene { boxes: vec![("the Sun".into(), (40.0, 40.0, 60.0, 60.0))], lines: vec![("the boundary".into(), (0.0, 50.0), (100.0, 50.0), 1.0)], thin: vec![], frame: (0.0, 0.0, 100.0, 100.0) };
        let labels = vec![Label { text: "30".into(), at: (50.0, 50.0), gap: 10.0, colour: RGBColor(0, 0, 0), size: 12.0 }];
        let placed = place(labels, &scene);
        assert!(overlaps(&placed, &scene).is_empty(), "{:?}", placed[0].ink);
        // Forced onto the line, it is reported.
        let mut p = placed;
        p[0].ink = (45.0, 45.0, 55.0, 55.0);
        let o = overlaps(&p, &scene);
        assert!(o.contains(&"label '30' overlaps the Sun".to_string()) && o.contains(&"label '30' overlaps the boundary".to_string()), "{o:?}");
    }
}
