//! `ttau grid`: the simulations, the triangles, the fold and the boundary,
//! each simulation named by its number in Table 1 of Paper II (`sim`), as
//! the README, docs/method.md and the maps name them.

use trampedach::{Grid, Topology};

use crate::cli::node_name;
use crate::draw::describe;

pub fn print(grid: &Grid, out: &mut String) {
    let nodes = grid.nodes();
    say!(out, "# {} simulations from {}, by number in Table 1 of Paper II (sim; c7: column 7 of a file, not in Table 1)", nodes.len(), describe(grid));
    say!(out, "#  sim  column    Teff[K]  log g       alpha  sigma_alpha");
    // In Table 1's order; nodes that are not in it after, by column.
    let mut order: Vec<usize> = (0..nodes.len()).collect();
    order.sort_by_key(|&k| (nodes[k].sim.is_none(), nodes[k].sim.unwrap_or(0), k));
    for k in order {
        let n = &nodes[k];
        say!(out, "{:>6} {:7} {:10.3} {:6.3} {:11.8} {:12.8}", node_name(grid, k), k + 1, n.teff, n.log_g, n.alpha, n.sigma_alpha);
    }
    let tris = grid.triangles();
    let how = match grid.topology() {
        Topology::Routine => "the routine's triangles (its topology, upright in (log10 Teff, log g))",
        Topology::Delaunay => "Delaunay triangles in (log10 Teff, log g)",
    };
    say!(out, "# {} {how}; vertices by sim, counter-clockwise, and as (Teff, log g)", tris.len());
    say!(out, "# tri  sims            vertices");
    let names = |v: &[usize; 3]| v.map(|k| node_name(grid, k));
    for (t, v) in tris.iter().enumerate() {
        let p = v.map(|i| (nodes[i].teff, nodes[i].log_g));
        let [a, b, c] = names(v);
        say!(out, "{:5} {a:>4} {b:>4} {c:>4}   ({:.0}, {:.3}) ({:.0}, {:.3}) ({:.0}, {:.3})", t + 1, p[0].0, p[0].1, p[1].0, p[1].1, p[2].0, p[2].1);
    }
    for f in grid.folded() {
        let mut s = names(f);
        s.sort_by_key(|n| (n.parse::<u32>().unwrap_or(u32::MAX), n.clone()));
        say!(out, "# folded over in (log10 Teff, log g), not used: the triangle of simulations {} {} {}", s[0], s[1], s[2]);
    }
    let boundary: Vec<String> = grid.boundary().iter().map(|&k| node_name(grid, k)).collect();
    say!(out, "# boundary (outside: the value of its nearest point), simulations in order: {}", boundary.join(" "));
}
