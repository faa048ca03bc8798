//! `ttau map`: the picture of a quantity over the grid, with tracks.

use trampedach::{Grid, Topology};

use crate::cli::{Context, Exit};
use crate::draw::map::{Map, Quantity};
use crate::draw::{describe, render};
use crate::track;

pub fn map(c: &Context, out: &mut String) -> Result<bool, Exit> {
    let file = c.o.out.as_deref().ok_or("map needs --out FILE.svg or FILE.png")?;
    let quantity = Quantity::parse(&c.o.quantity)?;
    if !(file.ends_with(".svg") || file.ends_with(".png")) {
        return Err(format!("{file}: the file name must end in .svg or .png").into());
    }
    let tracks = c.o.tracks.iter().map(track::read).collect::<Result<Vec<_>, Exit>>()?;
    let other;
    let grids: Vec<&Grid> = if c.o.compare {
        let flip = match c.grid.topology() {
            Topology::Routine => Topology::Delaunay,
            Topology::Delaunay => Topology::Routine,
        };
        other = c.grid.with_topology(flip).map_err(|e| Exit::Fail(format!("IERR {}: {e}", e.code())))?;
        let mut g = vec![c.grid, &other];
        g.sort_by_key(|g| g.topology() != Topology::Routine);
        g
    } else {
        vec![c.grid]
    };
    let size = if c.o.compare { (1500, 660) } else { (900, 660) };
    let picture = Map { grids, relation: c.relation, quantity, tracks: &tracks };
    let drawn = render(file, size, &picture)?;
    say!(out, "wrote {file} ({} of {})", quantity.label(), describe(c.grid));
    if drawn.overlaps.is_empty() {
        say!(out, "{} labels placed, none overlapping another label, a marker, the boundary, the fold or a track", drawn.labels);
    } else {
        say!(out, "{} labels placed; {} overlapping:", drawn.labels, drawn.overlaps.len());
        for o in &drawn.overlaps {
            say!(out, "  {o}");
        }
    }
    Ok(drawn.missing)
}
