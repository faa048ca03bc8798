//! `ttau alpha`, `ttau q`, `ttau t`, `ttau tau-eff`: values at a point, with IERR in words.

use trampedach::Error;

use crate::cli::{Context, Exit, meaning, number};

pub fn alpha(c: &Context, out: &mut String) -> Result<bool, Exit> {
    let (teff, log_g) = c.point()?;
    let (a, s) = (c.grid.alpha(teff, log_g), c.grid.sigma_alpha(teff, log_g));
    match (&a, &s) {
        (Ok(a), Ok(s)) => say!(out, "alpha = {:.8}  sigma_alpha = {:.8}  ({})", a.value, s.value, meaning(&Ok::<_, Error>(*a), true)),
        _ => say!(out, "{}", meaning(&a, true)),
    }
    Ok(a.is_err())
}

/// q or T at each TAU given.
pub fn depths(c: &Context, q: bool, out: &mut String) -> Result<bool, Exit> {
    let (teff, log_g) = c.point()?;
    if c.o.words.len() < 4 {
        return Err("give at least one TAU".into());
    }
    let ttau = c.grid.ttau(c.relation);
    say!(out, "# relation {}, Teff = {teff} K, log g = {log_g}", c.relation.name());
    let mut failed = false;
    for w in &c.o.words[3..] {
        let tau = number(Some(w), "TAU")?;
        let r = if q {
            ttau.hopf_q(teff, log_g, tau).map(|h| h.map(|v| format!("q = {:.10}  dq/dtau = {:.6e}", v.q, v.dq_dtau)))
        } else {
            ttau.t_of_tau(teff, log_g, tau).map(|h| h.map(|v| format!("T = {:.4} K  dT/dtau = {:.6e} K", v.t, v.dt_dtau)))
        };
        failed |= r.is_err();
        match &r {
            Ok(v) => say!(out, "tau = {tau:<12e} {}  ({})", v.value, meaning(&r, c.uses_grid())),
            Err(Error::InvalidArgument { name: "tau", .. }) => say!(out, "tau = {tau:<12e} {}", meaning(&r, c.uses_grid())),
            // Not about this depth (no data, a bad point): said once.
            Err(_) => {
                say!(out, "{}", meaning(&r, c.uses_grid()));
                break;
            }
        }
    }
    Ok(failed)
}

pub fn tau_eff(c: &Context, out: &mut String) -> Result<bool, Exit> {
    let (teff, log_g) = c.point()?;
    let r = c.grid.ttau(c.relation).tau_eff(teff, log_g);
    match &r {
        Ok(t) => say!(out, "tau_eff = {:.10}  (relation {}; {})", t.value, c.relation.name(), meaning(&r, c.uses_grid())),
        Err(_) => say!(out, "{}", meaning(&r, c.uses_grid())),
    }
    Ok(r.is_err())
}
