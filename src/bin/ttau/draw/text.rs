//! Text set as the compiled-in font says: its width, its ascent, its ink
//! and its pixels. (plotters' own setting of a line ignores each glyph's
//! side bearing, so that `log g = 4.438` came out as `log g= 4.438`.)

use std::sync::LazyLock;

use ab_glyph::{Font, FontRef, PxScale, ScaleFont, point};

/// DejaVu Sans, compiled in (assets/fonts): the tool needs no font library.
pub const FONT_BYTES: &[u8] = include_bytes!("../../../../assets/fonts/DejaVuSans.ttf");

static FONT: LazyLock<FontRef<'static>> = LazyLock::new(|| FontRef::try_from_slice(FONT_BYTES).expect("the compiled-in font is a TrueType font"));

/// A line of text at a font size (px, ascent + descent, as plotters counts it).
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    /// Advance width, px.
    pub width: f64,
    /// Above the baseline, px.
    pub ascent: f64,
    /// Below the baseline, px (positive).
    pub descent: f64,
}

impl Layout {
    pub fn height(&self) -> f64 {
        self.ascent + self.descent
    }
}

/// Walks the line as the font sets it: each glyph with its pen position
/// (kerning included, the top of the line at y = 0) goes to `glyph`; the
/// advance of the whole line is returned.
fn set(text: &str, size: f64, mut glyph: impl FnMut(ab_glyph::Glyph)) -> f32 {
    let scale = PxScale::from(size as f32);
    let f = FONT.as_scaled(scale);
    let (mut x, mut prev) = (0f32, None);
    for c in text.chars() {
        let id = f.glyph_id(c);
        if let Some(p) = prev {
            x += f.kern(p, id);
        }
        prev = Some(id);
        glyph(id.with_scale_and_position(scale, point(x, f.ascent())));
        x += f.h_advance(id);
    }
    x
}

/// The advance of each glyph and the kerning between them, summed.
pub fn layout(text: &str, size: f64) -> Layout {
    let f = FONT.as_scaled(PxScale::from(size as f32));
    let width = set(text, size, |_| ());
    Layout { width: f64::from(width), ascent: f64::from(f.ascent()), descent: -f64::from(f.descent()) }
}

/// The font size of an SVG `font-size` (one em) whose ascent + descent is `size`.
pub fn em(size: f64) -> f64 {
    let upem = f64::from(FONT.units_per_em().unwrap_or(2048.0));
    size * upem / f64::from(FONT.height_unscaled())
}

/// Each glyph's outline, set with the top of the line (the ascent) at y = 0
/// and the pen starting at x = 0: `put(x, y, coverage)` for every pixel.
pub fn rasterize(text: &str, size: f64, mut put: impl FnMut(i32, i32, f32)) {
    set(text, size, |g| {
        if let Some(o) = FONT.outline_glyph(g) {
            let b = o.px_bounds();
            o.draw(|gx, gy, cov| put(b.min.x as i32 + gx as i32, b.min.y as i32 + gy as i32, cov));
        }
    });
}

/// The box of the ink (x0, y0, x1, y1), set as [`rasterize`] sets it; None for blank text.
pub fn ink(text: &str, size: f64) -> Option<(f64, f64, f64, f64)> {
    let mut b = None::<(f64, f64, f64, f64)>;
    set(text, size, |g| {
        if let Some(o) = FONT.outline_glyph(g) {
            let r = o.px_bounds();
            let r = (f64::from(r.min.x), f64::from(r.min.y), f64::from(r.max.x), f64::from(r.max.y));
            b = Some(b.map_or(r, |a| (a.0.min(r.0), a.1.min(r.1), a.2.max(r.2), a.3.max(r.3))));
        }
    });
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The space between "g" and "=" is kept: the ink of "g =" is wider than
    /// that of "g=" by about the space's advance.
    #[test]
    fn spaces_and_bearings_are_kept() {
        let (a, b) = (ink("g =", 20.0).unwrap(), ink("g=", 20.0).unwrap());
        let space = layout(" ", 20.0).width;
        assert!(((a.2 - a.0) - (b.2 - b.0) - space).abs() < 1.5, "{a:?} {b:?} {space}");
        let l = layout("Teff", 12.0);
        assert!((l.height() - 12.0).abs() < 0.01 && l.width > 15.0 && l.width < 22.0, "{l:?}");
    }
}
