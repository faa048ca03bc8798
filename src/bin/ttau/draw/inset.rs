//! The fold, magnified: a box in a free corner of the map that shows the
//! routine's folded triangle with Teff stretched until its width shows (on
//! the paper's grid it is a sliver a few pixels wide at the page's scale).

use plotters::prelude::*;
use trampedach::Grid;

use super::labels::{self, Label, Point, Scene};
use super::map::Chart;
use super::overlay::{FOLD, draw_label, fold_name, free_spot, square};
use super::{DrawResult, Drawn};
use crate::cli::node_name;

const W: f64 = 170.0;
const H: f64 = 150.0;

pub fn draw<DB: DrawingBackend>(chart: &Chart<DB>, grid: &Grid, fold: &[usize; 3], scene: &mut Scene) -> DrawResult<Drawn>
where
    DB::ErrorType: 'static,
{
    let f = scene.frame;
    // The corners of the frame, and beside or below the legend.
    let legend = scene.boxes.iter().find(|b| b.0 == "the legend").map(|b| b.1);
    let mut corners = vec![(f.0 + 8.0, f.1 + 8.0), (f.2 - 8.0 - W, f.1 + 8.0), (f.0 + 8.0, f.3 - 8.0 - H), (f.2 - 8.0 - W, f.3 - 8.0 - H)];
    if let Some(l) = legend {
        corners.extend([(l.2 + 8.0, l.1), (l.0, l.3 + 8.0)]);
    }
    let Some((x, y)) = free_spot(scene, W, H, &corners) else { return Ok(Drawn::default()) };
    // The inset's own plane: its title above, room for labels each side.
    let (ix0, ix1, iy0, iy1) = (x + 30.0, x + W - 30.0, y + 42.0, y + H - 12.0);
    let data: Vec<(f64, f64)> = fold.iter().map(|&k| (-grid.nodes()[k].teff.log10(), -grid.nodes()[k].log_g)).collect();
    let (xa, xb) = data.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| (a.0.min(p.0), a.1.max(p.0)));
    let (ya, yb) = data.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, p| (a.0.min(p.1), a.1.max(p.1)));
    // y = -log g: up on the map, as there.
    let to = |p: (f64, f64)| -> Point { (ix0 + (p.0 - xa) / (xb - xa) * (ix1 - ix0), iy1 - (p.1 - ya) / (yb - ya) * (iy1 - iy0)) };
    // How much more Teff is stretched than on the map.
    let (m0, m1) = (chart.backend_coord(&(xa, ya)), chart.backend_coord(&(xb, ya)));
    let stretch = (ix1 - ix0) / f64::from((m1.0 - m0.0).max(1));
    let plot = chart.plotting_area().strip_coord_spec();
    let base = plot.get_base_pixel();
    let p = |q: Point| (q.0.round() as i32 - base.0, q.1.round() as i32 - base.1);
    plot.draw(&Rectangle::new([p((x, y)), p((x + W, y + H))], WHITE.mix(0.92).filled()))?;
    plot.draw(&Rectangle::new([p((x, y)), p((x + W, y + H))], BLACK.mix(0.5).stroke_width(1)))?;
    let title = ("sans-serif", 12).into_font();
    plot.draw(&Text::new(format!("the fold ({})", fold_name(grid, fold).trim_start_matches("simulations ").replace(" and", ",")), p((x + 6.0, y + 5.0)), title.clone()))?;
    plot.draw(&Text::new(format!("Teff stretched x{stretch:.0}"), p((x + 6.0, y + 20.0)), title))?;
    let pts: Vec<Point> = data.iter().map(|&d| to(d)).collect();
    let ring: Vec<(i32, i32)> = [0, 1, 2, 0].iter().map(|&k| p(pts[k])).collect();
    plot.draw(&Polygon::new(ring[..3].to_vec(), FOLD.mix(0.55).filled()))?;
    plot.draw(&PathElement::new(ring.clone(), FOLD.stroke_width(3)))?;
    let mut inner = Scene { frame: (x + 2.0, y + 36.0, x + W - 2.0, y + H - 2.0), ..Scene::default() };
    // The fold's edges on the boundary, black as on the map.
    let b = grid.boundary();
    for (i, j) in [(0, 1), (1, 2), (2, 0)] {
        let on = b.iter().zip(b.iter().cycle().skip(1)).any(|(&u, &v)| (u, v) == (fold[i], fold[j]) || (v, u) == (fold[i], fold[j]));
        if on {
            plot.draw(&PathElement::new(vec![p(pts[i]), p(pts[j])], BLACK.stroke_width(2)))?;
        }
        inner.lines.push(("the fold".into(), pts[i], pts[j], 1.5));
    }
    let mut marks = Vec::new();
    for (k, &q) in fold.iter().zip(&pts) {
        plot.draw(&Circle::new(p(q), 3, BLACK.filled()))?;
        inner.boxes.push((format!("the marker of {}", node_name(grid, *k)), square(q, 3.5)));
        marks.push(Label { text: node_name(grid, *k), at: q, gap: 3.0, colour: BLACK, size: 12.0 });
    }
    let placed = labels::place(marks, &inner);
    for l in &placed {
        draw_label(&plot, l)?;
    }
    let overlaps = labels::overlaps(&placed, &inner).into_iter().map(|o| format!("{o} (in the inset of the fold, {})", fold_name(grid, fold))).collect();
    scene.boxes.push(("the fold's inset".into(), (x, y, x + W, y + H)));
    Ok(Drawn { missing: false, labels: placed.len(), overlaps })
}
