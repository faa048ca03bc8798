//! `ttau profile`: the picture of q(tau) at one star or several.

use crate::cli::{Context, Exit, number};
use crate::draw::profile::Profile;
use crate::draw::render;

pub fn profile(c: &Context, out: &mut String) -> Result<bool, Exit> {
    let file = c.o.out.as_deref().ok_or("profile needs --out FILE.svg or FILE.png")?;
    let words = &c.o.words[1..];
    if words.is_empty() || words.len() % 2 != 0 {
        return Err("give TEFF LOGG, or several pairs".into());
    }
    let stars: Vec<(f64, f64)> = words.chunks(2).map(|p| Ok((number(Some(&p[0]), "TEFF")?, number(Some(&p[1]), "LOGG")?))).collect::<Result<_, String>>()?;
    render(file, (900, 600), &Profile { grid: c.grid, stars: &stars })?;
    let list: Vec<String> = stars.iter().map(|(t, g)| format!("Teff = {t} K, log g = {g}")).collect();
    say!(out, "wrote {file} (q(tau) at {})", list.join("; "));
    Ok(false)
}
