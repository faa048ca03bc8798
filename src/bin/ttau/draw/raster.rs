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
        let a = c.alpha.min(1.0);
        for (p, v) in self.px[k..k + 3].iter_mut().zip([c.rgb.0, c.rgb.1, c.rgb.2]) {
            *p = (f64::from(*p) * (1.0 - a) + f64::from(v) * a).round() as u8;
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
        let (w, h) = (self.w as usize, self.h as usize);
        let mut small = vec![0u8; 3 * w * h];
        let fine_w = w * S as usize;
        for y in 0..h {
            for x in 0..w {
                for c in 0..3 {
                    let mut sum = 0u32;
                    for j in 0..S as usize {
                        let row = (y * S as usize + j) * fine_w;
                        for i in 0..S as usize {
                            sum += u32::from(self.px[3 * (row + x * S as usize + i) + c]);
                        }
                    }
                    small[3 * (y * w + x) + c] = ((sum + (S * S / 2) as u32) / (S * S) as u32) as u8;
                }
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
    /// An RGB image, each of its pixels k x k sub-pixels.
    fn blit_bitmap(&mut self, pos: BackendCoord, (iw, ih): (u32, u32), src: &[u8]) -> Result<()> {
        let (fw, fh, z) = (self.w * S, self.h * S, self.k);
        for y in 0..ih as i32 * z {
            let fy = pos.1 * z + y;
            if fy < 0 || fy >= fh {
                continue;
            }
            for x in 0..iw as i32 * z {
                let fx = pos.0 * z + x;
                if fx < 0 || fx >= fw {
                    continue;
                }
                let k = 3 * ((y / z) as usize * iw as usize + (x / z) as usize);
                let f = 3 * (fy as usize * fw as usize + fx as usize);
                self.px[f..f + 3].copy_from_slice(&src[k..k + 3]);
            }
        }
        Ok(())
    }
}
