//! # trampedach
//!
//! Outer boundary physics for 1D stellar structure and evolution codes,
//! calibrated on the grid of 3D convection simulations of Trampedach et al.
//! (2014, MNRAS 442, 805 and 445, 4366): the mixing-length parameter alpha,
//! the T(tau) relation `T^4 = (3/4) Teff^4 [tau + q(tau)]`, both interpolated
//! as the routine distributed with the paper does (its triangles in
//! (log10 Teff, log10 g), Steffen's cubic in log10 tau), with the paper's
//! data file compiled in, and the atmosphere integrated with that relation
//! and the caller's opacity.
//!
//! Units everywhere: Teff and T in K, log g = log10 of g in cm s^-2, tau the
//! Rosseland optical depth (linear), P in dyn cm^-2, kappa in cm^2 g^-1.
//!
//! ```
//! let grid = trampedach::Grid::embedded();
//! // The solar simulation (node 2 of TtauFeH0.dat): its alpha, exactly.
//! let sun = grid.alpha(5774.501, 4.438).unwrap();
//! assert_eq!(sun.value, 1.76738799);
//! assert!(sun.is_inside());
//! let tau_eff = grid.tau_eff(5774.501, 4.438).unwrap().value;
//! assert!((tau_eff - 0.5189).abs() < 1e-4);
//! ```
//!
//! The safe core knows nothing of C or Fortran; [`ffi`] is the C-ABI boundary
//! used by the shared library, and the only module with `unsafe`.
#![deny(unsafe_code)]
#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]
// `!(x > 0.0)` is how NaN is refused along with the other bad values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

// The modules, floor by floor: each uses only those above it.
pub mod error;
mod fastlog;
mod hermite;
mod ode;
mod roots;
mod data;
mod located;
mod triangulation;
mod cells;
mod locate;
mod hopf;
mod grid;
mod relation;
mod ttau;
mod atmosphere;
#[allow(unsafe_code)]
pub mod ffi;

pub use atmosphere::{Atmosphere, AtmosphereBase, AtmosphereBaseP, DEFAULT_START_FACTOR, DEFAULT_TOLERANCE, Opacity, OpacityError, Stats};
pub use data::Node;
pub use error::Error;
pub use grid::{AlphaD, Grid, Source, same_simulation};
pub use hopf::{Hopf, Hopf2};
pub use located::{Interp, Location, Outside};
pub use relation::{Relation, hyp2f1_1c};
pub use triangulation::Topology;
pub use ttau::{Temperature, TemperatureD, Ttau};

/// A small deterministic generator (xorshift) for the unit tests.
#[cfg(test)]
pub(crate) struct TestRng(pub u64);

#[cfg(test)]
impl TestRng {
    /// Uniform in [0, 1).
    pub(crate) fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}
