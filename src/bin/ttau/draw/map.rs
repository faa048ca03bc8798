//! `ttau map`: a quantity over (Teff, log g), one panel per grid (the same
//! grid on other triangles, to compare) with one colour bar. The field is a
//! raster image of the plotting area, one value per pixel, embedded once (a
//! small SVG); the lines, markers and labels are drawn over it
//! ([`super::overlay`]).

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use trampedach::{Error, Grid, Interp, Relation, Topology};

use super::axes::{TeffAxis, colour, colour_bar, faded, plane};
use super::{DrawResult, Drawn, Picture, describe, overlay, triangles_name};
use crate::track::Track;

#[derive(Clone, Copy)]
pub enum Quantity {
    Alpha,
    SigmaAlpha,
    TauEff,
}

impl Quantity {
    pub fn parse(s: &str) -> Result<Quantity, String> {
        match s {
            "alpha" => Ok(Quantity::Alpha),
            "sigma_alpha" => Ok(Quantity::SigmaAlpha),
            "tau_eff" => Ok(Quantity::TauEff),
            _ => Err(format!("unknown quantity '{s}': alpha, sigma_alpha or tau_eff")),
        }
    }
    pub fn label(self) -> &'static str {
        match self {
            Quantity::Alpha => "mixing-length alpha",
            Quantity::SigmaAlpha => "sigma of alpha",
            Quantity::TauEff => "tau_eff",
        }
    }
    fn value(self, grid: &Grid, ttau: trampedach::Ttau<'_>, teff: f64, log_g: f64) -> Result<Interp<f64>, Error> {
        match self {
            Quantity::Alpha => grid.alpha(teff, log_g),
            Quantity::SigmaAlpha => grid.sigma_alpha(teff, log_g),
            Quantity::TauEff => ttau.tau_eff(teff, log_g),
        }
    }
}

/// Maps of one quantity on each grid, side by side, tracks over each.
pub struct Map<'a> {
    pub grids: Vec<&'a Grid>,
    pub relation: Relation,
    pub quantity: Quantity,
    pub tracks: &'a [Track],
}

pub type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<TeffAxis, RangedCoordf64>>;

/// The field over a panel's plotting area: per pixel, row by row, the value
/// and whether it is inside the triangles (None: not computed).
struct Field {
    size: (u32, u32),
    values: Vec<Option<(f64, bool)>>,
}

/// The value at the centre of each pixel of the chart's plotting area.
fn field<DB: DrawingBackend>(chart: &Chart<DB>, grid: &Grid, relation: Relation, q: Quantity) -> Field {
    let ((x0, x1), (y0, y1)) = plane(grid);
    let (a, b) = (chart.backend_coord(&(x0, y0)), chart.backend_coord(&(x1, y1)));
    let (xs, ys) = chart.plotting_area().get_pixel_range();
    let ttau = grid.ttau(relation);
    let mut values = Vec::with_capacity(xs.len() * ys.len());
    for py in ys.clone() {
        let y = y0 + (py - a.1) as f64 * (y1 - y0) / (b.1 - a.1) as f64;
        for px in xs.clone() {
            let x = x0 + (px - a.0) as f64 * (x1 - x0) / (b.0 - a.0) as f64;
            values.push(q.value(grid, ttau, 10f64.powf(-x), -y).ok().map(|v| (v.value, v.is_inside())));
        }
    }
    Field { size: (xs.len() as u32, ys.len() as u32), values }
}

/// The field as an RGB image: viridis inside, faded outside, white where missing.
fn image(f: &Field, range: (f64, f64)) -> Vec<u8> {
    f.values
        .iter()
        .flat_map(|v| {
            let c = match v {
                Some((v, true)) => colour(*v, range),
                Some((v, false)) => faded(colour(*v, range)),
                None => WHITE,
            };
            [c.0, c.1, c.2]
        })
        .collect()
}

impl Picture for Map<'_> {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, _zoom: u32) -> DrawResult<Drawn>
    where
        DB::ErrorType: 'static,
    {
        area.fill(&WHITE)?;
        let (w, h) = area.dim_in_pixel();
        let (maps, bar) = area.split_horizontally(w as i32 - 120);
        let (maps, note_area) = maps.split_vertically(h as i32 - 38);
        let panels = maps.split_evenly((1, self.grids.len()));
        let q = self.quantity;
        let mut charts = Vec::new();
        for (panel, grid) in panels.iter().zip(&self.grids) {
            let caption = if self.grids.len() > 1 { format!("{}: {}", q.label(), triangles_name(grid)) } else { format!("{}: {}", q.label(), describe(grid)) };
            let ((x0, x1), (y0, y1)) = plane(grid);
            let mut chart = ChartBuilder::on(panel).caption(caption, ("sans-serif", 17)).margin(12).x_label_area_size(42).y_label_area_size(52).build_cartesian_2d(TeffAxis(x0..x1), y0..y1)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc("Teff [K]")
                .y_desc("log g [cgs]")
                .label_style(("sans-serif", 13))
                .axis_desc_style(("sans-serif", 14))
                .y_label_formatter(&|y| format!("{:.1}", -y))
                .draw()?;
            let f = field(&chart, grid, self.relation, q);
            charts.push((chart, f, *grid));
        }
        let inside: Vec<f64> = charts.iter().flat_map(|c| c.1.values.iter().filter_map(|v| v.filter(|v| v.1).map(|v| v.0))).collect();
        if inside.is_empty() {
            let g = self.grids[0];
            let e = q.value(g, g.ttau(self.relation), 5774.0, 4.438).err().map_or("no values".to_string(), |e| format!("IERR {}: {e}", e.code()));
            return Err(format!("nothing to map: {e}").into());
        }
        let (lo, hi) = inside.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, &v| (a.0.min(v), a.1.max(v)));
        let (lo, hi) = if lo < hi { (lo, hi) } else { (lo - 0.5, lo + 0.5) };
        let mut drawn = Drawn::default();
        for (chart, f, grid) in &charts {
            let plot = chart.plotting_area().strip_coord_spec();
            plot.draw(&BitMapElement::with_owned_buffer((0, 0), f.size, image(f, (lo, hi))).ok_or("the field's image")?)?;
            drawn.missing |= f.values.iter().any(Option::is_none);
            let d = overlay::draw(chart, grid, self.tracks)?;
            drawn.labels += d.labels;
            drawn.overlaps.extend(d.overlaps);
        }
        let font = ("sans-serif", 13).into_font().color(&BLACK.mix(0.85));
        note_area.draw(&Text::new("Faded: outside the triangles, the value of the nearest point of their boundary (IERR = 1).", (64, 0), font.clone()))?;
        if let Some(names) = self.grids.iter().find(|g| g.topology() == Topology::Routine).and_then(|g| g.folded().first().map(|f| overlay::fold_name(g, f))) {
            note_area.draw(&Text::new(format!("Red: the fold, the routine's triangle of {names}, which folds over and is not used."), (64, 17), font))?;
        }
        colour_bar(&bar, lo, hi, q.label())?;
        Ok(drawn)
    }
}
