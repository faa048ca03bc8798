//! `ttau profile`: q(tau) at one star for every relation, or the grid's at
//! several stars; a light grid, a colour-blind-safe palette on white.

use plotters::coord::Shift;
use plotters::prelude::*;
use trampedach::{Grid, Relation};

use super::{DrawResult, Drawn, ON_WHITE, Picture, describe};

pub struct Profile<'a> {
    pub grid: &'a Grid,
    pub stars: &'a [(f64, f64)],
}

/// (legend, drawn thick, points)
type Curve = (String, bool, Vec<(f64, f64)>);

impl Profile<'_> {
    fn curves(&self) -> Vec<Curve> {
        let grid = self.grid;
        let xs: Vec<f64> = (0..=900).map(|k| -5.5 + 9.0 * k as f64 / 900.0).collect();
        let curve = |r: Relation, (teff, log_g): (f64, f64)| -> Vec<(f64, f64)> {
            let ttau = grid.ttau(r);
            xs.iter().filter_map(|&x| ttau.hopf_q(teff, log_g, 10f64.powf(x)).ok().map(|h| (x, h.value.q))).collect()
        };
        match self.stars {
            [star] => Relation::ALL.iter().filter(|r| !r.needs_table() || grid.has_hopf()).map(|&r| (r.name().to_string(), r == Relation::Grid, curve(r, *star))).collect(),
            _ => self.stars.iter().map(|&(t, g)| (format!("Teff = {t} K, log g = {g}"), true, curve(Relation::Grid, (t, g)))).collect(),
        }
    }
}

impl Picture for Profile<'_> {
    fn zooms(&self) -> bool {
        true
    }
    /// Sizes are the picture's pixels times `zoom`.
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, zoom: u32) -> DrawResult<Drawn>
    where
        DB::ErrorType: 'static,
    {
        let z = zoom;
        let (zi, zf) = (z as i32, f64::from(z));
        area.fill(&WHITE)?;
        let curves = self.curves();
        let (lo, hi) = curves.iter().flat_map(|c| c.2.iter().map(|p| p.1)).fold((f64::INFINITY, f64::NEG_INFINITY), |a, q| (a.0.min(q), a.1.max(q)));
        let pad = 0.05 * (hi - lo).max(0.1);
        let caption = match self.stars {
            [(t, g)] => format!("q(tau) at Teff = {t} K, log g = {g}  ({})", describe(self.grid)),
            _ => format!("q(tau) of the grid relation ({})", describe(self.grid)),
        };
        let mut chart = ChartBuilder::on(area)
            .caption(caption, ("sans-serif", 17.0 * zf))
            .margin(14 * zi)
            .x_label_area_size(44 * zi)
            .y_label_area_size(56 * zi)
            .build_cartesian_2d(-5.5..3.5, (lo - pad)..(hi + pad))?;
        chart
            .configure_mesh()
            .bold_line_style(BLACK.mix(0.12).stroke_width(z))
            .light_line_style(TRANSPARENT)
            .axis_style(BLACK.stroke_width(z))
            .set_all_tick_mark_size(5 * zi)
            .label_style(("sans-serif", 13.0 * zf))
            .axis_desc_style(("sans-serif", 14.0 * zf))
            .x_desc("log10 tau (Rosseland)")
            .y_desc("q(tau)")
            .draw()?;
        for (k, (name, thick, pts)) in curves.into_iter().enumerate() {
            let colour = ON_WHITE[k % ON_WHITE.len()];
            let width = if thick { 3 * z } else { 2 * z };
            chart.draw_series(LineSeries::new(pts, colour.stroke_width(width)))?.label(name).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24 * zi, y)], colour.stroke_width(width)));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::Coordinate(18 * zi, 14 * zi))
            .label_font(("sans-serif", 14.0 * zf))
            .margin(16 * zi)
            .legend_area_size(34 * zi)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK.mix(0.5).stroke_width(z))
            .draw()?;
        Ok(Drawn::default())
    }
}
