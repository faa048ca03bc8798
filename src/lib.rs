//! # trampedach
//!
//! Outer boundary physics for 1D stellar structure and evolution codes,
//! calibrated on the grid of 3D convection simulations of Trampedach et al.
//! (2014, MNRAS 442, 805 and 445, 4366): the mixing-length parameter alpha
//! and the T(tau) relation `T^4 = (3/4) Teff^4 [tau + q(tau)]`, interpolated
//! linearly on the Delaunay triangulation of the grid in (log10 Teff, log10 g).
//!
//! Units everywhere: Teff and T in K, log g = log10 of g in cm s^-2, tau the
//! Rosseland optical depth (linear).
//!
//! ```
//! let grid = trampedach::Grid::embedded();
//! let sun = grid.alpha(5774.0, 4.438).unwrap();
//! assert_eq!(sun.value, 1.764);
//! assert!(sun.is_inside());
//! ```
//!
//! The safe core knows nothing of C or Fortran; [`ffi`] is the C-ABI boundary
//! used by the shared library.

mod data;
pub mod error;
pub mod ffi;
mod grid;
mod hopf;
mod relation;
mod steffen;
mod triangulation;

pub use data::Node;
pub use error::Error;
pub use grid::{AlphaD, Grid, Interp, Location, Outside, Source, Temperature, TemperatureD, Ttau, same_simulation};
pub use hopf::Hopf;
pub use relation::{Relation, hyp2f1_1c};
