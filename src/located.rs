//! A value and where it was found: inside the grid's triangles, or outside
//! them and taken at the nearest point of their boundary.

use crate::error::Error;

/// A point outside the grid, and the boundary point its values come from.
///
/// The nearest point is kept as found, in (log10 Teff, log g): its Teff is
/// computed only when asked for, so that a value outside the grid costs no
/// more than an interpolated one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outside {
    /// Requested effective temperature, K.
    pub teff: f64,
    /// Requested log10 g (cgs).
    pub log_g: f64,
    /// Nearest boundary point in (log10 Teff, log10 g).
    nearest: (f64, f64),
}

impl Outside {
    /// The point (Teff in K, log g) and its nearest boundary point `nearest`
    /// in (log10 Teff, log g).
    pub(crate) fn new(teff: f64, log_g: f64, nearest: (f64, f64)) -> Outside {
        Outside { teff, log_g, nearest }
    }

    /// Effective temperature of the nearest boundary point, K.
    pub fn nearest_teff(&self) -> f64 {
        (self.nearest.0 * std::f64::consts::LN_10).exp()
    }

    /// log10 g (cgs) of the nearest boundary point.
    pub fn nearest_log_g(&self) -> f64 {
        self.nearest.1
    }
}

impl From<Outside> for Error {
    fn from(o: Outside) -> Error {
        Error::Outside { teff: o.teff, log_g: o.log_g, nearest_teff: o.nearest_teff(), nearest_log_g: o.nearest_log_g() }
    }
}

/// Whether a value was interpolated inside the grid or taken at its boundary.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Location {
    /// Inside the grid's triangles (or on their boundary).
    Inside,
    /// Outside: the value is that of the nearest boundary point.
    Outside(Outside),
}

impl Location {
    /// The location of (Teff in K, log g) from what point location found:
    /// None inside, else the nearest boundary point in (log10 Teff, log g).
    #[inline(always)]
    pub(crate) fn of(teff: f64, log_g: f64, nearest: Option<(f64, f64)>) -> Location {
        match nearest {
            None => Location::Inside,
            Some(n) => Location::Outside(Outside::new(teff, log_g, n)),
        }
    }
}

/// A value and where it was found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interp<T> {
    /// The value.
    pub value: T,
    /// Inside the grid, or outside and taken at the nearest boundary point.
    pub location: Location,
}

impl<T> Interp<T> {
    /// True if (Teff, log g) was inside the grid.
    pub fn is_inside(&self) -> bool {
        self.location == Location::Inside
    }

    /// The value transformed, at the same location.
    pub fn map<U>(self, f: impl FnOnce(T) -> U) -> Interp<U> {
        Interp { value: f(self.value), location: self.location }
    }

    /// The value if the point was inside, else [`Error::Outside`].
    pub fn inside_only(self) -> Result<T, Error> {
        match self.location {
            Location::Inside => Ok(self.value),
            Location::Outside(o) => Err(o.into()),
        }
    }
}
