//! What is drawn over a map's field: the triangles, the fold, the boundary,
//! the tracks and their legend, the Sun, the simulations, and the labels
//! placed clear of each other, of the markers and of those lines.

use plotters::prelude::*;
use trampedach::Grid;

use plotters::coord::Shift;

use super::inset;
use super::labels::{self, Label, Placed, Point, Rect, Scene};
use super::map::Chart;
use super::{DrawResult, Drawn};
use crate::cli::node_name;
use crate::track::Track;

/// Track colours, chosen against viridis (none is purple, blue, teal, green
/// or yellow), each with a dark halo (the last, black, with a white one).
const TRACKS: [(RGBColor, RGBColor); 5] = [
    (RGBColor(255, 255, 255), RGBColor(0, 0, 0)),
    (RGBColor(230, 85, 13), RGBColor(0, 0, 0)),
    (RGBColor(255, 130, 210), RGBColor(0, 0, 0)),
    (RGBColor(255, 170, 20), RGBColor(0, 0, 0)),
    (RGBColor(0, 0, 0), RGBColor(255, 255, 255)),
];

pub const FOLD: RGBColor = RGBColor(220, 20, 20);
const SUN: (f64, f64) = (5774.0, 4.438);

/// The fold's simulations, as "simulations 3, 4 and 12".
pub fn fold_name(grid: &Grid, f: &[usize; 3]) -> String {
    let mut s: Vec<String> = f.iter().map(|&k| node_name(grid, k)).collect();
    s.sort_by_key(|n| (n.parse::<u32>().unwrap_or(u32::MAX), n.clone()));
    format!("simulations {}, {} and {}", s[0], s[1], s[2])
}

fn track_style(k: usize) -> (RGBColor, RGBColor) {
    TRACKS[k % TRACKS.len()]
}

pub fn draw<DB: DrawingBackend>(chart: &Chart<DB>, grid: &Grid, tracks: &[Track]) -> DrawResult<Drawn>
where
    DB::ErrorType: 'static,
{
    let area = chart.plotting_area();
    let at = |k: usize| (-grid.nodes()[k].teff.log10(), -grid.nodes()[k].log_g);
    let px = |p: (f64, f64)| -> Point {
        let c = chart.backend_coord(&p);
        (c.0 as f64, c.1 as f64)
    };
    let (xs, ys) = chart.plotting_area().get_pixel_range();
    let mut scene = Scene { frame: (xs.start as f64, ys.start as f64, xs.end as f64 - 1.0, ys.end as f64 - 1.0), ..Scene::default() };
    for t in grid.triangles() {
        area.draw(&PathElement::new(vec![at(t[0]), at(t[1]), at(t[2]), at(t[0])], BLACK.mix(0.4)))?;
        for e in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            scene.thin.push((px(at(e.0)), px(at(e.1))));
        }
    }
    // A folded triangle takes no part: filled red, so that a sliver shows.
    let mut labels: Vec<Label> = Vec::new();
    for f in grid.folded() {
        let ring: Vec<(f64, f64)> = [f[0], f[1], f[2], f[0]].iter().map(|&k| at(k)).collect();
        area.draw(&Polygon::new(ring[..3].to_vec(), FOLD.mix(0.55).filled()))?;
        area.draw(&PathElement::new(ring.clone(), FOLD.stroke_width(3)))?;
        for w in ring.windows(2) {
            scene.lines.push(("the fold".into(), px(w[0]), px(w[1]), 1.5));
        }
        let c = ring[..3].iter().fold((0.0, 0.0), |a, p| (a.0 + p.0 / 3.0, a.1 + p.1 / 3.0));
        labels.push(Label { text: "fold".into(), at: px(c), gap: 3.0, colour: FOLD, size: 13.0 });
    }
    let mut boundary: Vec<(f64, f64)> = grid.boundary().iter().map(|&k| at(k)).collect();
    boundary.push(boundary[0]);
    area.draw(&PathElement::new(boundary.clone(), BLACK.stroke_width(2)))?;
    for w in boundary.windows(2) {
        scene.lines.push(("the boundary".into(), px(w[0]), px(w[1]), 1.0));
    }
    draw_tracks(chart, tracks, &mut scene)?;
    let sun = (-SUN.0.log10(), -SUN.1);
    area.draw(&(EmptyElement::at(sun) + Circle::new((0, 0), 8, RED.stroke_width(2))))?;
    scene.boxes.push(("the Sun".into(), square(px(sun), 9.5)));
    for k in 0..grid.nodes().len() {
        area.draw(&Circle::new(at(k), 3, BLACK.filled()))?;
    }
    for k in 0..grid.nodes().len() {
        scene.boxes.push((format!("the marker of {}", node_name(grid, k)), square(px(at(k)), 3.5)));
    }
    if !tracks.is_empty() {
        legend(chart, tracks, &mut scene)?;
    }
    let inset = match grid.folded().first() {
        Some(f) => inset::draw(chart, grid, f, &mut scene)?,
        None => Drawn::default(),
    };
    labels.insert(0, Label { text: "Sun".into(), at: px(sun), gap: 9.0, colour: RED, size: 13.0 });
    for k in 0..grid.nodes().len() {
        labels.push(Label { text: node_name(grid, k), at: px(at(k)), gap: 3.0, colour: BLACK, size: 12.0 });
    }
    let placed = labels::place(labels, &scene);
    let plot = chart.plotting_area().strip_coord_spec();
    for p in &placed {
        draw_label(&plot, p)?;
    }
    let mut overlaps = labels::overlaps(&placed, &scene);
    overlaps.extend(inset.overlaps);
    Ok(Drawn { missing: false, labels: placed.len() + inset.labels, overlaps })
}

/// A label in the picture's pixels, with a white halo; a leader to its
/// point when set apart from it (always for the fold's).
pub fn draw_label<DB: DrawingBackend>(plot: &DrawingArea<DB, Shift>, p: &Placed) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    let base = plot.get_base_pixel();
    let e = edge_towards(p.ink, p.at);
    if p.text == "fold" || (e.0 - p.at.0).hypot(e.1 - p.at.1) > 12.0 {
        let colour = if p.text == "fold" { FOLD.to_rgba() } else { BLACK.mix(0.6) };
        plot.draw(&PathElement::new(vec![(e.0 as i32 - base.0, e.1 as i32 - base.1), (p.at.0 as i32 - base.0, p.at.1 as i32 - base.1)], colour.stroke_width(1)))?;
    }
    let halo = ("sans-serif", p.size).into_font().color(&WHITE.mix(0.85));
    for (dx, dy) in [(-1, 0), (1, 0), (0, -1), (0, 1)] {
        plot.draw(&Text::new(p.text.clone(), (p.origin.0 - base.0 + dx, p.origin.1 - base.1 + dy), halo.clone()))?;
    }
    plot.draw(&Text::new(p.text.clone(), (p.origin.0 - base.0, p.origin.1 - base.1), ("sans-serif", p.size).into_font().color(&p.colour)))?;
    Ok(())
}

/// The first of these top-left corners where a w x h box meets no box and
/// no line of the scene and stays in its frame.
pub fn free_spot(scene: &Scene, w: f64, h: f64, corners: &[Point]) -> Option<Point> {
    let f = scene.frame;
    let clear = |r: Rect| {
        r.0 >= f.0 && r.1 >= f.1 && r.2 <= f.2 && r.3 <= f.3
            && scene.boxes.iter().all(|b| !(r.0 < b.1.2 && b.1.0 < r.2 && r.1 < b.1.3 && b.1.1 < r.3))
            && scene.lines.iter().all(|l| !labels::crosses(r, l.1, l.2))
    };
    corners.iter().copied().find(|&(x, y)| clear((x, y, x + w, y + h)))
}

/// Each track a halo and a core, a dot at its start; lines for the labels
/// to keep clear of.
fn draw_tracks<DB: DrawingBackend>(chart: &Chart<DB>, tracks: &[Track], scene: &mut Scene) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    let area = chart.plotting_area();
    let px = |p: (f64, f64)| -> Point {
        let c = chart.backend_coord(&p);
        (c.0 as f64, c.1 as f64)
    };
    for (k, track) in tracks.iter().enumerate() {
        let (core, halo) = track_style(k);
        for seg in &track.segments {
            let pts: Vec<(f64, f64)> = seg.iter().map(|&(t, g)| (-t.log10(), -g)).collect();
            area.draw(&PathElement::new(pts.clone(), halo.stroke_width(6)))?;
            area.draw(&PathElement::new(pts.clone(), core.stroke_width(3)))?;
            if let Some(&p) = pts.first() {
                area.draw(&Circle::new(p, 4, core.filled()))?;
                area.draw(&Circle::new(p, 4, halo.stroke_width(1)))?;
            }
            for w in pts.windows(2) {
                scene.lines.push((format!("the track '{}'", track.name), px(w[0]), px(w[1]), 3.0));
            }
            if let Some(&p) = pts.first() {
                scene.boxes.push((format!("the start of the track '{}'", track.name), square(px(p), 5.0)));
            }
        }
    }
    Ok(())
}

pub fn square(p: Point, r: f64) -> Rect {
    (p.0 - r, p.1 - r, p.0 + r, p.1 + r)
}

/// The point of the box's edge nearest to p.
fn edge_towards(r: Rect, p: Point) -> Point {
    (p.0.clamp(r.0, r.2), p.1.clamp(r.1, r.3))
}

/// The tracks' names beside their line styles, in the first corner of the
/// plotting area where the box meets no marker and no line.
fn legend<DB: DrawingBackend>(chart: &Chart<DB>, tracks: &[Track], scene: &mut Scene) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    let size = 13.0;
    let row = 20.0;
    let width = 46.0 + tracks.iter().map(|t| super::text::layout(&t.name, size).width).fold(0.0, f64::max) + 10.0;
    let height = 8.0 + row * tracks.len() as f64;
    let f = scene.frame;
    let corners = [(f.0 + 8.0, f.1 + 8.0), (f.0 + 8.0, f.3 - 8.0 - height), (f.2 - 8.0 - width, f.1 + 8.0), (f.2 - 8.0 - width, f.3 - 8.0 - height)];
    let (x, y) = free_spot(scene, width, height, &corners).unwrap_or(corners[0]);
    let plot = chart.plotting_area().strip_coord_spec();
    let base = plot.get_base_pixel();
    let (x0, y0) = (x as i32 - base.0, y as i32 - base.1);
    plot.draw(&Rectangle::new([(x0, y0), (x0 + width as i32, y0 + height as i32)], WHITE.mix(0.9).filled()))?;
    plot.draw(&Rectangle::new([(x0, y0), (x0 + width as i32, y0 + height as i32)], BLACK.mix(0.5).stroke_width(1)))?;
    for (k, t) in tracks.iter().enumerate() {
        let (core, halo) = track_style(k);
        let yk = y0 + 4 + (row * k as f64 + row / 2.0) as i32;
        plot.draw(&PathElement::new(vec![(x0 + 8, yk), (x0 + 36, yk)], halo.stroke_width(6)))?;
        plot.draw(&PathElement::new(vec![(x0 + 8, yk), (x0 + 36, yk)], core.stroke_width(3)))?;
        let font = TextStyle::from(("sans-serif", size).into_font()).pos(plotters::style::text_anchor::Pos::new(plotters::style::text_anchor::HPos::Left, plotters::style::text_anchor::VPos::Center));
        plot.draw(&Text::new(t.name.clone(), (x0 + 46, yk), font))?;
    }
    scene.boxes.push(("the legend".into(), (x, y, x + width, y + height)));
    Ok(())
}
