//! The library against the interpolation routine distributed with the
//! paper, as MESA-contrib's hydro_Ttau runs it on the real TtauFeH0.dat:
//! its triangles (tests/data/routine_mesh.txt) and its values at 2139
//! points in and around the grid (tests/data/routine_reference.txt; both
//! files say how they were made).

use std::collections::BTreeSet;

use trampedach::{Grid, Location, Topology};

const TAUS: [f64; 6] = [1e-4, 1e-2, 0.3, 2.0 / 3.0, 3.0, 50.0];

struct Row {
    teff: f64,
    log_g: f64,
    kind: String,
    walk: bool,
    alpha: f64,
    ierr: i32,
    qierr: i32,
    q: [(f64, f64); 6],
    tau_eff: f64,
}

fn reference() -> Vec<Row> {
    let text = include_str!("data/routine_reference.txt");
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            assert_eq!(f.len(), 21, "{l}");
            let x = |k: usize| f[k].parse::<f64>().unwrap();
            Row {
                teff: x(0),
                log_g: x(1),
                kind: f[2].to_string(),
                walk: f[3] == "1",
                alpha: x(4),
                ierr: f[5].parse().unwrap(),
                qierr: f[6].parse().unwrap(),
                q: std::array::from_fn(|k| (x(7 + 2 * k), x(8 + 2 * k))),
                tau_eff: x(19),
            }
        })
        .collect()
}

/// The routine's triangles and boundary nodes, as file columns (1-based).
fn mesh() -> (BTreeSet<[usize; 3]>, BTreeSet<usize>) {
    let (mut tris, mut boundary) = (BTreeSet::new(), BTreeSet::new());
    for l in include_str!("data/routine_mesh.txt").lines().filter(|l| !l.starts_with('#')) {
        let f: Vec<usize> = l.split_whitespace().skip(1).map(|v| v.parse().unwrap()).collect();
        match l.as_bytes()[0] {
            b'T' => {
                tris.insert(sorted([f[0], f[1], f[2]]));
            }
            b'B' => {
                boundary.insert(f[0]);
            }
            _ => panic!("{l}"),
        }
    }
    (tris, boundary)
}

fn sorted(mut t: [usize; 3]) -> [usize; 3] {
    t.sort();
    t
}

/// |a - b| relative to 1 or to their size, whichever is larger.
fn diff(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1.0)
}

#[test]
fn the_triangles_are_the_routines() {
    let grid = Grid::embedded();
    assert!(grid.shifted() && grid.topology() == Topology::Routine);
    let (tris, boundary) = mesh();
    assert_eq!((tris.len(), boundary.len()), (60, 12));
    // Nodes of the embedded grid are the file's columns, in order.
    let col = |t: [usize; 3]| sorted(t.map(|i| i + 1));
    let upright: BTreeSet<[usize; 3]> = grid.triangles().into_iter().map(col).collect();
    let folded: BTreeSet<[usize; 3]> = grid.folded().iter().map(|&t| col(t)).collect();
    assert_eq!(upright.len(), 59);
    assert_eq!(folded, BTreeSet::from([[6, 11, 32]]));
    assert_eq!(upright.union(&folded).copied().collect::<BTreeSet<_>>(), tris);
    assert_eq!(grid.boundary().iter().map(|i| i + 1).collect::<BTreeSet<_>>(), boundary);
}

/// The routine's node shifts are for the 37 simulations, whatever the
/// source calls them: Table 1 (Teff cut to whole kelvin) gets the same
/// triangles as the file.
#[test]
fn table1_gets_the_same_triangles() {
    let sims = |g: &Grid| -> BTreeSet<[u32; 3]> {
        g.triangles().into_iter().map(|t| {
            let mut s = t.map(|i| g.nodes()[i].sim.expect("a simulation of Table 1"));
            s.sort();
            s
        }).collect()
    };
    let (file, table) = (Grid::embedded(), Grid::table1());
    assert!(table.shifted() && !table.has_hopf());
    assert_eq!(sims(&file), sims(&table));
}

/// alpha, q and dq/dtau at six depths, and tau_eff, equal the routine's to
/// 1e-12 at every point; IERR too, but at the nodes on the boundary, which
/// the routine may call outside (its search treats a point on a boundary
/// edge as exterior) and the library inside. q is compared wherever the
/// routine found every row of q where it found alpha: in the fold (between
/// the boundary edge of columns 6 and 32 and column 11) its searches for
/// the rows alternate between the triangles and the boundary, so its q
/// there mixes the two; the library takes q there, as alpha, from the
/// triangles.
fn check_against_the_routine(grid: &Grid) {
    let boundary: BTreeSet<usize> = grid.boundary().iter().copied().collect();
    let rows = reference();
    assert_eq!(rows.len(), 2139);
    let (mut worst_alpha, mut worst_q, mut worst_dq, mut worst_tau) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut flags_differ, mut walk_dependent, mut mixed) = (0, 0, 0);
    for r in &rows {
        let a = grid.alpha(r.teff, r.log_g).unwrap();
        worst_alpha = worst_alpha.max(diff(a.value, r.alpha));
        assert!(diff(a.value, r.alpha) <= 1e-12, "alpha at ({}, {}) {}: {} vs {}", r.teff, r.log_g, r.kind, a.value, r.alpha);
        let ierr = if a.is_inside() { 0 } else { 1 };
        let node = grid.nodes().iter().position(|n| n.teff == r.teff && n.log_g == r.log_g);
        let boundary_node = node.is_some_and(|k| boundary.contains(&k));
        if ierr != r.ierr {
            assert!(
                r.kind == "node" && r.ierr == 1 && boundary_node,
                "IERR at ({}, {}) {}: {ierr} vs {}",
                r.teff,
                r.log_g,
                r.kind,
                r.ierr
            );
            flags_differ += 1;
        }
        walk_dependent += r.walk as usize;
        if r.qierr != r.ierr && !boundary_node {
            assert!(r.walk && a.is_inside(), "({}, {}) {}", r.teff, r.log_g, r.kind);
            mixed += 1;
            continue;
        }
        for (k, &tau) in TAUS.iter().enumerate() {
            let h = grid.hopf_q(r.teff, r.log_g, tau).unwrap();
            assert_eq!(h.is_inside(), a.is_inside());
            let (q, dq) = r.q[k];
            worst_q = worst_q.max(diff(h.value.q, q));
            worst_dq = worst_dq.max(diff(h.value.dq_dtau, dq));
            assert!(diff(h.value.q, q) <= 1e-12 && diff(h.value.dq_dtau, dq) <= 1e-12, "q at ({}, {}), tau = {tau}: {:?} vs {q} {dq}", r.teff, r.log_g, h.value);
        }
        let tau = grid.tau_eff(r.teff, r.log_g).unwrap().value;
        worst_tau = worst_tau.max(diff(tau, r.tau_eff));
        assert!(diff(tau, r.tau_eff) <= 1e-12, "tau_eff at ({}, {}): {tau} vs {}", r.teff, r.log_g, r.tau_eff);
    }
    eprintln!(
        "{}: against the routine at {} points: alpha {worst_alpha:.1e}, q {worst_q:.1e}, dq/dtau {worst_dq:.1e} (relative above 1), tau_eff {worst_tau:.1e}; \
         IERR differs at {flags_differ} boundary nodes; the routine's alpha depends on its start at {walk_dependent} points; \
         q not compared at {mixed} points of the fold, where the routine's rows of q are not all found where its alpha is",
        grid.source(),
        rows.len()
    );
    assert!(flags_differ <= boundary.len() && mixed < 200);
}

#[test]
fn the_embedded_grid_gives_the_routines_numbers() {
    check_against_the_routine(&Grid::embedded());
}

#[test]
fn the_shipped_file_gives_the_routines_numbers() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/data/TtauFeH0.dat");
    check_against_the_routine(&Grid::from_path(path).unwrap());
}

/// The routine's answer in the fold (between the boundary edge of file
/// columns 6 and 32 and column 11) and at column 11 itself, from a cold
/// start: inside, on the upright triangles, column 11's own alpha at it.
#[test]
fn the_fold_is_inside_as_the_routine_answers_from_a_cold_start() {
    let grid = Grid::embedded();
    let rows = reference();
    let fold: Vec<&Row> = rows.iter().filter(|r| r.kind == "fold").collect();
    assert_eq!(fold.len(), 150);
    for r in &fold {
        assert!(r.walk && r.ierr == 0, "({}, {})", r.teff, r.log_g);
        assert!(grid.alpha(r.teff, r.log_g).unwrap().is_inside());
        assert!(grid.hopf_q(r.teff, r.log_g, 1.0).unwrap().is_inside());
    }
    // The routine's own rows of q there are found outside for some depths.
    let mixed = fold.iter().filter(|r| r.qierr != 0).count();
    eprintln!("the fold: {} points, alpha inside at every one; the routine's q rows partly outside at {mixed}", fold.len());
    assert!(mixed > 100, "{mixed}");
    let n11 = &grid.nodes()[10];
    let a = grid.alpha(n11.teff, n11.log_g).unwrap();
    assert_eq!((a.value, a.location), (n11.alpha, Location::Inside));
    // Just beyond the convex hull at column 11, the value comes from the
    // boundary edge 6-32 (inside the hull), as the routine's does.
    let beyond = grid.alpha(n11.teff - 1.0, n11.log_g).unwrap();
    let Location::Outside(o) = beyond.location else { panic!("outside") };
    let (n6, n32) = (&grid.nodes()[5], &grid.nodes()[31]);
    assert!(o.nearest_teff() > n32.teff.min(n6.teff) && o.nearest_teff() > n11.teff, "{o:?}");
    assert!((beyond.value - a.value).abs() > 0.01, "the value jumps across the hull there: {} vs {}", beyond.value, a.value);
}

/// Paper II: "a triangular plateau of alpha ~ 1.76 ... along the main
/// sequence and going up to log g ~ 3.0": along Teff = 5000 K, log g 4.4 to
/// 3.2, alpha stays within [1.73, 1.78] on the routine's triangles (not on
/// the Delaunay triangles of (log10 Teff, log g)).
#[test]
fn paper_iis_plateau() {
    let routine = Grid::embedded();
    let delaunay = routine.with_topology(Topology::Delaunay).unwrap();
    let (mut lo, mut hi, mut delaunay_hi) = (f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for k in 0..=120 {
        let log_g = 3.2 + 1.2 * k as f64 / 120.0;
        let a = routine.alpha(5000.0, log_g).unwrap();
        assert!(a.is_inside());
        lo = lo.min(a.value);
        hi = hi.max(a.value);
        delaunay_hi = delaunay_hi.max(delaunay.alpha(5000.0, log_g).unwrap().value);
    }
    eprintln!("alpha along 5000 K, log g 3.2-4.4: routine {lo:.4}-{hi:.4}, Delaunay up to {delaunay_hi:.4}");
    assert!(lo >= 1.73 && hi <= 1.78, "{lo} {hi}");
    assert!(delaunay_hi > 1.8, "{delaunay_hi}");
}

/// The Delaunay triangulation of (log10 Teff, log g): 59 triangles, the
/// convex hull of 13 nodes, nothing folded; alpha differs from the
/// routine's by up to about 0.13 inside the grid.
#[test]
fn the_delaunay_triangulation_and_how_much_it_changes_alpha() {
    let routine = Grid::embedded();
    let delaunay = routine.with_topology(Topology::Delaunay).unwrap();
    assert_eq!((delaunay.triangles().len(), delaunay.boundary().len(), delaunay.folded().len()), (59, 13, 0));
    assert!(!delaunay.shifted());
    let (mut worst, mut at) = (0.0f64, (0.0, 0.0));
    let (mut n, mut over) = (0, 0);
    for i in 0..=300 {
        for j in 0..=300 {
            let teff = 4185.499 * (6901.799f64 / 4185.499).powf(i as f64 / 300.0);
            let log_g = 2.2 + 2.54 * j as f64 / 300.0;
            let (a, b) = (routine.alpha(teff, log_g).unwrap(), delaunay.alpha(teff, log_g).unwrap());
            if !(a.is_inside() && b.is_inside()) {
                continue;
            }
            let d = (a.value - b.value).abs();
            if d > worst {
                (worst, at) = (d, (teff, log_g));
            }
            n += 1;
            over += (d > 1e-3) as usize;
        }
    }
    eprintln!("routine vs Delaunay alpha: up to {worst:.3} at {at:?}; {:.0} % of {n} points differ by more than 1e-3", 100.0 * over as f64 / n as f64);
    assert!((0.1..0.2).contains(&worst), "{worst}");
}
