//! SVG pictures: plotters' SVG backend, with text placed and sized as the
//! PNG's ([`super::text`]): a `font-size` of one em whose ascent + descent
//! is the size asked for, the top of the line where the anchor says.

use std::cell::RefCell;
use std::rc::Rc;

use plotters::prelude::{DrawingBackend, SVGBackend};
use plotters_backend::text_anchor::{HPos, Pos, VPos};
use plotters_backend::{BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind, FontFamily, FontStyle, FontTransform};

use super::text;

type Result<T> = std::result::Result<T, DrawingErrorKind<std::io::Error>>;

pub struct Svg<'a> {
    inner: SVGBackend<'a>,
    /// The size of each raster image drawn, in order.
    images: Rc<RefCell<Vec<(u32, u32)>>>,
}

impl<'a> Svg<'a> {
    pub fn new(buf: &'a mut String, size: (u32, u32), images: Rc<RefCell<Vec<(u32, u32)>>>) -> Svg<'a> {
        Svg { inner: SVGBackend::with_string(buf, size), images }
    }
}

/// The SVG text, finished: each raster image (embedded at half its size, a
/// quarter of the bytes) drawn at its size again, and its MIME type said
/// as viewers need it (plotters writes `data:png`).
pub fn finish(text: &str, images: &[(u32, u32)]) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    for &(w, h) in images {
        let Some(i) = rest.find("<image ") else { break };
        let Some(end) = rest[i..].find("href=").map(|e| i + e) else { break };
        let tag = &rest[i..end];
        let fixed = match (tag.find(" width=\""), tag.find(" height=\"")) {
            (Some(a), Some(b)) if a < b => format!("{} width=\"{w}\" height=\"{h}\" preserveAspectRatio=\"none\" ", &tag[..a]),
            _ => tag.to_string(),
        };
        out.push_str(&rest[..i]);
        out.push_str(&fixed);
        rest = &rest[end..];
    }
    out.push_str(rest);
    out.replace("href=\"data:png;base64,", "href=\"data:image/png;base64,")
}

/// A text style as the SVG backend should write it: plotters writes
/// `font-size` = size / 1.24 and `dy = 0.76em` for a top anchor.
struct Written<'a, T: BackendTextStyle> {
    style: &'a T,
    size: f64,
    anchor: Pos,
}

impl<T: BackendTextStyle> BackendTextStyle for Written<'_, T> {
    type FontError = T::FontError;
    fn color(&self) -> BackendColor {
        self.style.color()
    }
    fn size(&self) -> f64 {
        self.size
    }
    fn transform(&self) -> FontTransform {
        self.style.transform()
    }
    fn style(&self) -> FontStyle {
        self.style.style()
    }
    fn anchor(&self) -> Pos {
        self.anchor
    }
    fn family(&self) -> FontFamily<'_> {
        self.style.family()
    }
    fn layout_box(&self, text: &str) -> std::result::Result<((i32, i32), (i32, i32)), Self::FontError> {
        self.style.layout_box(text)
    }
    fn draw<E, F: FnMut(i32, i32, BackendColor) -> std::result::Result<(), E>>(&self, text: &str, pos: BackendCoord, draw: F) -> std::result::Result<std::result::Result<(), E>, Self::FontError> {
        self.style.draw(text, pos, draw)
    }
}

impl DrawingBackend for Svg<'_> {
    type ErrorType = std::io::Error;
    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }
    fn ensure_prepared(&mut self) -> Result<()> {
        self.inner.ensure_prepared()
    }
    fn present(&mut self) -> Result<()> {
        self.inner.present()
    }
    fn draw_pixel(&mut self, p: BackendCoord, c: BackendColor) -> Result<()> {
        self.inner.draw_pixel(p, c)
    }
    fn draw_line<S: BackendStyle>(&mut self, a: BackendCoord, b: BackendCoord, s: &S) -> Result<()> {
        self.inner.draw_line(a, b, s)
    }
    fn draw_rect<S: BackendStyle>(&mut self, a: BackendCoord, b: BackendCoord, s: &S, fill: bool) -> Result<()> {
        self.inner.draw_rect(a, b, s, fill)
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(&mut self, path: I, s: &S) -> Result<()> {
        self.inner.draw_path(path, s)
    }
    fn draw_circle<S: BackendStyle>(&mut self, c: BackendCoord, r: u32, s: &S, fill: bool) -> Result<()> {
        self.inner.draw_circle(c, r, s, fill)
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(&mut self, v: I, s: &S) -> Result<()> {
        self.inner.fill_polygon(v, s)
    }
    /// At half the size each way, each pixel the mean of four.
    fn blit_bitmap(&mut self, pos: BackendCoord, (w, h): (u32, u32), src: &[u8]) -> Result<()> {
        let (hw, hh) = (w.div_ceil(2) as usize, h.div_ceil(2) as usize);
        let mut half = vec![0u8; 3 * hw * hh];
        for y in 0..hh {
            for x in 0..hw {
                for c in 0..3 {
                    let mut sum = 0u32;
                    let mut n = 0u32;
                    for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                        let (sx, sy) = (2 * x + dx, 2 * y + dy);
                        if sx < w as usize && sy < h as usize {
                            sum += u32::from(src[3 * (sy * w as usize + sx) + c]);
                            n += 1;
                        }
                    }
                    half[3 * (y * hw + x) + c] = ((sum + n / 2) / n) as u8;
                }
            }
        }
        self.images.borrow_mut().push((w, h));
        self.inner.blit_bitmap(pos, (hw as u32, hh as u32), &half)
    }
    fn draw_text<S: BackendTextStyle>(&mut self, s: &str, style: &S, pos: BackendCoord) -> Result<()> {
        let size = style.size();
        let written = 1.24 * text::em(size);
        if !matches!(style.transform(), FontTransform::None) {
            return self.inner.draw_text(s, &Written { style, size: written, anchor: style.anchor() }, pos);
        }
        // Placed here as a left, top anchor: the baseline at the ascent.
        let l = text::layout(s, size);
        let dx = match style.anchor().h_pos {
            HPos::Left => 0.0,
            HPos::Right => -l.width,
            HPos::Center => -l.width / 2.0,
        };
        let top = match style.anchor().v_pos {
            VPos::Top => 0.0,
            VPos::Center => -l.height() / 2.0,
            VPos::Bottom => -l.height(),
        };
        let dy = top + l.ascent - 0.76 * text::em(size);
        let at = (pos.0 + dx.round() as i32, pos.1 + dy.round() as i32);
        self.inner.draw_text(s, &Written { style, size: written, anchor: Pos::new(HPos::Left, VPos::Top) }, at)
    }
    fn estimate_text_size<S: BackendTextStyle>(&self, s: &str, style: &S) -> Result<(u32, u32)> {
        let l = text::layout(s, style.size());
        Ok((l.width.round() as u32, l.height().round() as u32))
    }
}
