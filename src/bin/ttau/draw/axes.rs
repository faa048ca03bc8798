//! The map's plane and scales: Teff logarithmic and increasing to the left,
//! log g increasing downwards (an HR diagram), the colour of a value, the
//! colour bar.

use plotters::coord::Shift;
use plotters::prelude::*;
use trampedach::Grid;

use super::DrawResult;

/// Round Teff values for the (logarithmic) Teff axis, in K.
const TEFF_TICKS: [f64; 7] = [4000.0, 4500.0, 5000.0, 5500.0, 6000.0, 6500.0, 7000.0];

/// The Teff axis: x = -log10 Teff, ticks at round Teff, labelled in K.
#[derive(Clone)]
pub struct TeffAxis(pub std::ops::Range<f64>);

impl Ranged for TeffAxis {
    type FormatOption = plotters::coord::ranged1d::NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let f = (value - self.0.start) / (self.0.end - self.0.start);
        limit.0 + (f * (limit.1 - limit.0) as f64).round() as i32
    }

    fn key_points<Hint: plotters::coord::ranged1d::KeyPointHint>(&self, _hint: Hint) -> Vec<f64> {
        TEFF_TICKS.iter().map(|t| -t.log10()).filter(|x| self.0.contains(x)).collect()
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.0.clone()
    }
}

impl plotters::coord::ranged1d::ValueFormatter<f64> for TeffAxis {
    fn format(value: &f64) -> String {
        format!("{:.0}", 10f64.powf(-value))
    }
}

/// The plane is drawn in x = -log10 Teff and y = -log g, so that Teff
/// increases to the left and log g downwards, as in an HR diagram.
pub fn plane(grid: &Grid) -> ((f64, f64), (f64, f64)) {
    let u = grid.nodes().iter().map(|n| n.teff.log10());
    let v = grid.nodes().iter().map(|n| n.log_g);
    let (umin, umax) = u.fold((f64::INFINITY, f64::NEG_INFINITY), |a, x| (a.0.min(x), a.1.max(x)));
    let (vmin, vmax) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |a, x| (a.0.min(x), a.1.max(x)));
    let (mu, mv) = (0.07 * (umax - umin), 0.07 * (vmax - vmin));
    ((-umax - mu, -umin + mu), (-vmax - mv, -vmin + mv))
}

/// The colour of a value on the map's scale (viridis).
pub fn colour(v: f64, (lo, hi): (f64, f64)) -> RGBColor {
    ViridisRGB::get_color_normalized(v.clamp(lo, hi), lo, hi)
}

/// A colour faded towards white: the map outside the triangles.
pub fn faded(c: RGBColor) -> RGBColor {
    let fade = |v: u8| ((v as f64) * 0.35 + 255.0 * 0.65).round() as u8;
    RGBColor(fade(c.0), fade(c.1), fade(c.2))
}

/// The colour bar, with ticks at round values and its quantity along it.
pub fn colour_bar<DB: DrawingBackend>(bar: &DrawingArea<DB, Shift>, lo: f64, hi: f64, label: &str) -> DrawResult<()>
where
    DB::ErrorType: 'static,
{
    let mut cb = ChartBuilder::on(bar).margin_top(40).margin_bottom(52).margin_right(8).build_cartesian_2d(0.0..3.0, lo..hi)?;
    let steps = 100;
    cb.draw_series((0..steps).map(|k| {
        let (a, b) = (lo + (hi - lo) * k as f64 / steps as f64, lo + (hi - lo) * (k + 1) as f64 / steps as f64);
        Rectangle::new([(0.0, a), (1.0, b)], colour(0.5 * (a + b), (lo, hi)).filled())
    }))?;
    cb.draw_series(std::iter::once(Rectangle::new([(0.0, lo), (1.0, hi)], BLACK.stroke_width(1))))?;
    let (ticks, decimals) = round_ticks(lo, hi);
    let tick_font = TextStyle::from(("sans-serif", 13).into_font()).pos(plotters::style::text_anchor::Pos::new(
        plotters::style::text_anchor::HPos::Left,
        plotters::style::text_anchor::VPos::Center,
    ));
    cb.draw_series(ticks.into_iter().map(|v| EmptyElement::at((1.0, v)) + PathElement::new(vec![(0, 0), (5, 0)], BLACK) + Text::new(format!("{v:.decimals$}"), (8, 0), tick_font.clone())))?;
    let (bw, bh) = bar.dim_in_pixel();
    let font = ("sans-serif", 15).into_font().transform(FontTransform::Rotate270);
    bar.draw(&Text::new(label, (bw as i32 - 24, bh as i32 / 2 + 60), font))?;
    Ok(())
}

/// Ticks at round values (1, 2 or 5 times a power of ten apart) within
/// [lo, hi], and the decimals that show them.
pub fn round_ticks(lo: f64, hi: f64) -> (Vec<f64>, usize) {
    let raw = (hi - lo) / 5.0;
    let p = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0].into_iter().map(|m| m * p).find(|s| *s >= raw).unwrap_or(10.0 * p);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    let ticks = (first..=last).map(|k| k as f64 * step).collect();
    (ticks, (-step.log10().floor()).max(0.0) as usize)
}
