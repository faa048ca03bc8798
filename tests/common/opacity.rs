//! Opacities for the atmosphere tests: power laws with closed-form
//! atmospheres, and a toy but physical one (tests/README.md gives the
//! formulas and constants). Not a real opacity table: for tests only.
#![allow(dead_code)]

use trampedach::Opacity;

/// kappa = k0 P^a T^b (cgs): constant for a = b = 0.
pub fn power_law(k0: f64, a: f64, b: f64) -> impl Fn(f64, f64) -> Result<Opacity, i64> {
    move |lnp, lnt| Ok(Opacity { kappa: k0 * (a * lnp + b * lnt).exp(), dlnkap_dlnp: a, dlnkap_dlnt: b })
}

/// Boltzmann constant (erg/K) and atomic mass unit (g).
pub const K_B: f64 = 1.380649e-16;
pub const M_U: f64 = 1.66053906660e-24;
/// Mean molecular weight of the neutral solar mixture.
pub const MU: f64 = 1.3;
/// Hydrogen mass fraction and metallicity.
pub const X: f64 = 0.7;
pub const Z: f64 = 0.02;

/// The toy opacity at (ln P, ln T), P the gas pressure of an ideal gas with
/// mu = 1.3 (rho = P mu m_u / (k T)):
///
///   kappa = 2.5e-31 (Z/0.02) rho^(1/2) T^9           (H-, the textbook form)
///         + 0.2 (1 + X) / (1 + exp((1e4 K - T)/800 K)) (electron scattering, crude ionisation)
///         + 1e-4                                      (a floor: molecules, grains)
///
/// with its exact logarithmic derivatives.
pub fn toy(lnp: f64, lnt: f64) -> Result<Opacity, i64> {
    let (p, t) = (lnp.exp(), lnt.exp());
    let rho = p * MU * M_U / (K_B * t);
    let h_minus = 2.5e-31 * (Z / 0.02) * rho.sqrt() * t.powi(9);
    let ion = 1.0 / (1.0 + ((1e4 - t) / 800.0).exp());
    let es = 0.2 * (1.0 + X) * ion;
    let floor = 1e-4;
    let kappa = h_minus + es + floor;
    // d ln rho = d ln P - d ln T; d ln ion / d ln T = (1 - ion) T / 800.
    let dlnkap_dlnp = 0.5 * h_minus / kappa;
    let dlnkap_dlnt = (8.5 * h_minus + es * (1.0 - ion) * t / 800.0) / kappa;
    Ok(Opacity { kappa, dlnkap_dlnp, dlnkap_dlnt })
}

/// The radiation density constant a = 4 sigma / c, erg cm^-3 K^-4 (CODATA
/// 2018 sigma, exact c: MESA's crad).
pub const A_RAD: f64 = 4.0 * 5.670374419e-5 / 2.99792458e10;

/// The problem of the comparison with MESA's atm module (docs/performance.md):
/// kappa = 2.5e-31 rho^(1/2) T^9 for an ideal gas of mean molecular weight
/// 0.6 with radiation, P the total pressure: rho = (P - a T^4/3) mu m_u / (k T).
/// A gas pressure <= 0 is the routine's failure (ierr 1).
pub fn h_minus_rad(lnp: f64, lnt: f64) -> Result<Opacity, i64> {
    let (p, t) = (lnp.exp(), lnt.exp());
    let prad = A_RAD * t.powi(4) / 3.0;
    let pgas = p - prad;
    if pgas.is_nan() || pgas <= 0.0 {
        return Err(1);
    }
    let rho = pgas * 0.6 * M_U / (K_B * t);
    let kappa = 2.5e-31 * rho.sqrt() * t.powi(9);
    // d ln rho / d ln P = P / Pgas; d ln rho / d ln T = -4 Prad/Pgas - 1.
    Ok(Opacity { kappa, dlnkap_dlnp: 0.5 * p / pgas, dlnkap_dlnt: 9.0 - 0.5 * (1.0 + 4.0 * prad / pgas) })
}
