//! The pictures: into SVG or PNG by the file's extension, with the same
//! drawing code for both (PNG anti-aliased: [`raster`]; SVG text placed as
//! the PNG's: [`svg`]).

mod axes;
mod inset;
pub mod labels;
pub mod map;
mod overlay;
pub mod profile;
mod raster;
mod svg;
pub mod text;

use plotters::coord::Shift;
use plotters::prelude::*;

use trampedach::{Grid, Topology};

use crate::cli::Exit;

pub type DrawResult<T> = Result<T, Box<dyn std::error::Error>>;

/// What a picture says back: values that could not be computed (left
/// blank), the labels placed and those that overlap something.
#[derive(Default)]
pub struct Drawn {
    pub missing: bool,
    pub labels: usize,
    pub overlaps: Vec<String>,
}

/// A picture, drawn the same on any backend. `zoom`: pixels of the area
/// per pixel of the picture (a picture that says it can be drawn zoomed is
/// drawn so into a PNG: its curves then fall between pixels).
pub trait Picture {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, zoom: u32) -> DrawResult<Drawn>
    where
        DB::ErrorType: 'static;
    fn zooms(&self) -> bool {
        false
    }
}

/// Draw into an SVG or PNG file, by the file's extension. A file that
/// cannot be written is said in one line, `cannot write FILE: why`, before
/// anything is drawn; a name without either extension is a usage error.
pub fn render(out: &str, size: (u32, u32), plot: &impl Picture) -> Result<Drawn, Exit> {
    let svg = out.ends_with(".svg");
    if !svg && !out.ends_with(".png") {
        return Err(Exit::Usage(format!("{out}: the file name must end in .svg or .png")));
    }
    // The backends report a file they cannot create through several layers
    // of wrapping: try it first, and say the system's reason plainly.
    std::fs::File::create(out).map_err(|e| cannot_write(out, &e))?;
    let fail = |e: Box<dyn std::error::Error>| Exit::Fail(format!("cannot draw {out}: {e}"));
    let write = |e: &dyn std::fmt::Display| Exit::Fail(format!("cannot write {out}: {e}"));
    if svg {
        let images = std::rc::Rc::new(std::cell::RefCell::new(Vec::new()));
        let mut text = String::new();
        let r = {
            let area = svg::Svg::new(&mut text, size, images.clone()).into_drawing_area();
            let r = plot.draw(&area, 1).map_err(fail)?;
            area.present().map_err(|e| write(&e))?;
            r
        };
        std::fs::write(out, svg::finish(&text, &images.borrow())).map_err(|e| cannot_write(out, &e))?;
        Ok(r)
    } else {
        let (fine, zoom) = if plot.zooms() { (raster::Fine::native(out, size), raster::ZOOM) } else { (raster::Fine::new(out, size), 1) };
        let area = fine.into_drawing_area();
        let r = plot.draw(&area, zoom).map_err(fail)?;
        area.present().map_err(|e| write(&e))?;
        Ok(r)
    }
}

/// `cannot write FILE: the system's reason` (without its "(os error N)").
fn cannot_write(out: &str, e: &std::io::Error) -> Exit {
    let reason = e.to_string();
    let reason = reason.split(" (os error").next().unwrap_or(&reason);
    Exit::Fail(format!("cannot write {out}: {reason}"))
}

/// The grid's source for a caption; a synthetic test grid is called so.
pub fn describe(grid: &Grid) -> String {
    match grid.title() {
        Some(t) if t.to_ascii_uppercase().contains("SYNTHETIC") => format!("SYNTHETIC test grid, {}", grid.source()),
        _ => grid.source().to_string(),
    }
}

/// The triangles, for a caption.
pub fn triangles_name(grid: &Grid) -> &'static str {
    match grid.topology() {
        Topology::Routine => "the routine's triangles",
        Topology::Delaunay => "Delaunay triangles of (log10 Teff, log g)",
    }
}

/// Okabe & Ito's colour-blind-safe palette without its yellow (too pale
/// on white): blue, vermillion, bluish green, reddish purple, orange,
/// sky blue, black.
pub const ON_WHITE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];
