//! PNG pictures drawn at four times their size and averaged down, so that
//! lines, curves, circles and text come out anti-aliased; text set by
//! [`super::text`].

use plotters::prelude::{BitMapBackend, DrawingBackend};
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind};

use super::text;

/// Sub-pixels per pixel, each way.
const S: i32 = 4;

type Result<T> = std::result::Result<T, DrawingErrorKind<std::io::Error>>;

/// The fine canvas: RGB at S times the picture's size, each way.
struct Plane<'a> {
    w: i32,
    h: i32,
    px: &'a mut [u8],
}

impl DrawingBackend for Plane<'_> {
    type ErrorType = std::io::Error;
    fn get_size(&self) -> (u32, u32) {
        (self.w as u32, self.h as u32)
    }
    fn ensure_prepared(&mut self) -> Result<()> {
        Ok(())
    }
    fn present(&mut self) -> Result<()> {
        Ok(())
    }
    fn draw_pixel(&mut self, (x, y): BackendCoord, c: BackendColor) -> Result<()> {
        if x < 0 || y < 0 || x >= self.w || y >= self.h || c.alpha <= 0.0 {
            return Ok(());
        }
        let k = 3 * (y as usize * self.w as usize + x as usize);
        let p = &mut self.px[k..k + 3];
        if c.alpha >= 1.0 {
            p.copy_from_slice(&[c.rgb.0, c.rgb.1, c.rgb.2]);
        } else {
            let a = c.alpha;
            p[0] = (f64::from(p[0]) * (1.0 - a) + f64::from(c.rgb.0) * a).round() as u8;
            p[1] = (f64::from(p[1]) * (1.0 - a) + f64::from(c.rgb.1) * a).round() as u8;
            p[2] = (f64::from(p[2]) * (1.0 - a) + f64::from(c.rgb.2) * a).round() as u8;
        }
        Ok(())
    }
    /// Filled and opaque: row by row (a whole picture's background is a
    /// rectangle of 9 million sub-pixels).
    fn draw_rect<T: BackendStyle>(&mut self, a: BackendCoord, b: BackendCoord, style: &T, fill: bool) -> Result<()> {
        let c = style.color();
        if !fill || c.alpha < 1.0 {
            return plotters_backend::rasterizer::draw_rect(self, a, b, style, fill);
        }
        let (x0, x1) = (a.0.min(b.0).max(0), a.0.max(b.0).min(self.w - 1));
        let (y0, y1) = (a.1.min(b.1).max(0), a.1.max(b.1).min(self.h - 1));
        if x0 > x1 || y0 > y1 {
            return Ok(());
        }
        let rgb = [c.rgb.0, c.rgb.1, c.rgb.2];
        let row: Vec<u8> = (x0..=x1).flat_map(|_| rgb).collect();
        for y in y0..=y1 {
            let k = 3 * (y as usize * self.w as usize + x0 as usize);
            self.px[k..k + row.len()].copy_from_slice(&row);
        }
        Ok(())
    }
}

/// A style with its line width in sub-pixels.
struct Wide<'a, T: BackendStyle>(&'a T, i32);

impl<T: BackendStyle> BackendStyle for Wide<'_, T> {
    fn color(&self) -> BackendColor {
        self.0.color()
    }
    fn stroke_width(&self) -> u32 {
        self.0.stroke_width() * self.1 as u32
    }
}

/// A PNG file drawn on the fine canvas. Its coordinates are the picture's
/// pixels ([`Fine::new`]), or the fine canvas's own ([`Fine::native`]: for
/// a picture drawn at S times its size, whose lines then fall between the
/// picture's pixels).
pub struct Fine {
    path: String,
    w: i32,
    h: i32,
    /// Sub-pixels per coordinate unit: S, or 1 when native.
    k: i32,
    px: Vec<u8>,
}

/// How many sub-pixels a native picture draws per pixel.
pub const ZOOM: u32 = S as u32;

impl Fine {
    pub fn new(path: &str, (w, h): (u32, u32)) -> Fine {
        let (w, h) = (w as i32, h as i32);
        Fine { path: path.to_string(), w, h, k: S, px: vec![255; (3 * w * S * h * S) as usize] }
    }
    pub fn native(path: &str, size: (u32, u32)) -> Fine {
        Fine { k: 1, ..Fine::new(path, size) }
    }
    fn plane(&mut self) -> Plane<'_> {
        Plane { w: self.w * S, h: self.h * S, px: &mut self.px }
    }
    /// A point's centre on the fine canvas.
    fn centre(&self, (x, y): BackendCoord) -> BackendCoord {
        (x * self.k + self.k / 2, y * self.k + self.k / 2)
    }
}

impl DrawingBackend for Fine {
    type ErrorType = std::io::Error;
    fn get_size(&self) -> (u32, u32) {
        ((self.w * S / self.k) as u32, (self.h * S / self.k) as u32)
    }
    fn ensure_prepared(&mut self) -> Result<()> {
        Ok(())
    }
    /// Each pixel the mean of its S x S sub-pixels, written as PNG.
    fn present(&mut self) -> Result<()> {
        let (w, h, s) = (self.w as usize, self.h as usize, S as usize);
        let mut small = vec![0u8; 3 * w * h];
        let mut sums = vec![0u32; 3 * w];
        for y in 0..h {
            sums.iter_mut().for_each(|v| *v = 0);
            for fine in self.px[3 * w * s * s * y..3 * w * s * s * (y + 1)].chunks_exact(3 * w * s) {
                for (x, sub) in fine.chunks_exact(3 * s).enumerate() {
                    for px in sub.chunks_exact(3) {
                        sums[3 * x] += u32::from(px[0]);
                        sums[3 * x + 1] += u32::from(px[1]);
                        sums[3 * x + 2] += u32::from(px[2]);
                    }
                }
            }
            let n = (s * s) as u32;
            for (out, sum) in small[3 * w * y..3 * w * (y + 1)].iter_mut().zip(&sums) {
                *out = ((sum + n / 2) / n) as u8;
            }
        }
        let mut png = BitMapBackend::new(&self.path, (w as u32, h as u32));
        let io = |e: String| DrawingErrorKind::DrawingError(std::io::Error::other(e));
        png.blit_bitmap((0, 0), (w as u32, h as u32), &small).map_err(|e| io(e.to_string()))?;
        png.present().map_err(|e| io(e.to_string()))
    }
    fn draw_pixel(&mut self, (x, y): BackendCoord, c: BackendColor) -> Result<()> {
        let k = self.k;
        let mut p = self.plane();
        for j in 0..k {
            for i in 0..k {
                p.draw_pixel((x * k + i, y * k + j), c)?;
            }
        }
        Ok(())
    }
    fn draw_line<T: BackendStyle>(&mut self, from: BackendCoord, to: BackendCoord, style: &T) -> Result<()> {
        let (a, b, k) = (self.centre(from), self.centre(to), self.k);
        self.plane().draw_line(a, b, &Wide(style, k))
    }
    fn draw_rect<T: BackendStyle>(&mut self, a: BackendCoord, b: BackendCoord, style: &T, fill: bool) -> Result<()> {
        let k = self.k;
        if fill {
            // Inclusive of both corners' pixels, as plotters counts them.
            self.plane().draw_rect((a.0 * k, a.1 * k), (b.0 * k + k - 1, b.1 * k + k - 1), style, true)
        } else {
            let (a, b) = (self.centre(a), self.centre(b));
            self.plane().draw_rect(a, b, &Wide(style, k), false)
        }
    }
    fn draw_path<T: BackendStyle, I: IntoIterator<Item = BackendCoord>>(&mut self, path: I, style: &T) -> Result<()> {
        // Segment by segment, with round joins when opaque: plotters' own
        // outline of a path mitres its corners, which shoots spikes at
        // acute ones (a sliver triangle's).
        let path: Vec<BackendCoord> = path.into_iter().map(|p| self.centre(p)).collect();
        let k = self.k;
        let width = style.stroke_width() * k as u32;
        let mut p = self.plane();
        for w in path.windows(2) {
            p.draw_line(w[0], w[1], &Wide(style, k))?;
        }
        if style.color().alpha >= 1.0 && path.len() > 2 && width > 2 {
            for &v in &path[1..path.len() - 1] {
                p.draw_circle(v, width / 2, &style.color(), true)?;
            }
        }
        Ok(())
    }
    fn draw_circle<T: BackendStyle>(&mut self, c: BackendCoord, r: u32, style: &T, fill: bool) -> Result<()> {
        let (c, k) = (self.centre(c), self.k);
        self.plane().draw_circle(c, r * k as u32 + if fill { k as u32 / 2 } else { 0 }, &Wide(style, k), fill)
    }
    fn fill_polygon<T: BackendStyle, I: IntoIterator<Item = BackendCoord>>(&mut self, vert: I, style: &T) -> Result<()> {
        let v: Vec<BackendCoord> = vert.into_iter().map(|p| self.centre(p)).collect();
        self.plane().fill_polygon(v, style)
    }
    fn draw_text<T: BackendTextStyle>(&mut self, s: &str, style: &T, pos: BackendCoord) -> Result<()> {
        let size = style.size() * f64::from(self.k);
        let l = text::layout(s, size);
        let dx = match style.anchor().h_pos {
            HPos::Left => 0.0,
            HPos::Right => -l.width,
            HPos::Center => -l.width / 2.0,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0.0,
            VPos::Center => -l.height() / 2.0,
            VPos::Bottom => -l.height(),
        };
        let (dx, dy) = (dx.round() as i32, dy.round() as i32);
        let (colour, turn, origin) = (style.color(), style.transform(), (pos.0 * self.k, pos.1 * self.k));
        let mut p = self.plane();
        let mut result = Ok(());
        text::rasterize(s, size, |x, y, cov| {
            let (x, y) = turn.transform(x + dx, y + dy);
            if result.is_ok() {
                result = p.draw_pixel((origin.0 + x, origin.1 + y), BackendColor { alpha: colour.alpha * f64::from(cov), rgb: colour.rgb });
            }
        });
        result
    }
    fn estimate_text_size<T: BackendTextStyle>(&self, s: &str, style: &T) -> Result<(u32, u32)> {
        let l = text::layout(s, style.size());
        Ok((l.width.round() as u32, l.height().round() as u32))
    }
    /// An RGB image, each of its pixels k x k sub-pixels: each row of the
    /// image widened once, then copied k times.
    fn blit_bitmap(&mut self, pos: BackendCoord, (iw, ih): (u32, u32), src: &[u8]) -> Result<()> {
        let (fw, fh, z) = (self.w * S, self.h * S, self.k);
        let (x0, x1) = ((pos.0 * z).max(0), ((pos.0 + iw as i32) * z).min(fw));
        if x0 >= x1 {
            return Ok(());
        }
        let mut row = vec![0u8; 3 * (x1 - x0) as usize];
        for iy in 0..ih as i32 {
            for (i, fx) in (x0..x1).enumerate() {
                let k = 3 * (iy as usize * iw as usize + ((fx - pos.0 * z) / z) as usize);
                row[3 * i..3 * i + 3].copy_from_slice(&src[k..k + 3]);
            }
            for fy in ((pos.1 + iy) * z).max(0)..((pos.1 + iy + 1) * z).min(fh) {
                let f = 3 * (fy as usize * fw as usize + x0 as usize);
                self.px[f..f + row.len()].copy_from_slice(&row);
            }
        }
        Ok(())
    }
}
