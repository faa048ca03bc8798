//! Tracks drawn over a map (`--track FILE [--label TEXT]`): lines of
//! `Teff log_g` (K, cgs), `#` comments; a blank line starts a new segment.

use crate::cli::{Exit, TrackArg};

pub struct Track {
    /// What the legend calls it: `--label`, else from the file's name.
    pub name: String,
    pub segments: Vec<Vec<(f64, f64)>>,
}

pub fn read(arg: &TrackArg) -> Result<Track, Exit> {
    let path = &arg.file;
    let text = std::fs::read_to_string(path).map_err(|e| Exit::Fail(format!("{path}: {e}")))?;
    let mut segments: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for (k, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            if segments.last().is_some_and(|s| !s.is_empty()) {
                segments.push(Vec::new());
            }
            continue;
        }
        let f: Vec<f64> = line.split_whitespace().take(2).map(str::parse).collect::<Result<_, _>>().map_err(|_| Exit::Fail(format!("{path}, line {}: expected Teff and log g", k + 1)))?;
        match f.as_slice() {
            [t, g] if *t > 0.0 && t.is_finite() && g.is_finite() => segments.last_mut().unwrap().push((*t, *g)),
            _ => return Err(Exit::Fail(format!("{path}, line {}: expected Teff (K, > 0) and log g", k + 1))),
        }
    }
    segments.retain(|s| !s.is_empty());
    if segments.is_empty() {
        return Err(Exit::Fail(format!("{path}: no points")));
    }
    let stem = std::path::Path::new(path).file_stem().map_or(path.to_string(), |s| s.to_string_lossy().into_owned());
    Ok(Track { name: arg.label.clone().unwrap_or_else(|| label_of(&stem)), segments })
}

/// A file's name as a label: `track_0.7Msun` is "0.7 Msun", `my_track` "my track".
pub fn label_of(stem: &str) -> String {
    let lower = stem.to_ascii_lowercase();
    let rest = ["track_", "track-", "track"].iter().find(|p| lower.starts_with(*p) && stem.len() > p.len()).map_or(stem, |p| &stem[p.len()..]);
    let mut s = rest.replace(['_', '-'], " ");
    // "0.7Msun" -> "0.7 Msun"
    for unit in ["Msun", "Msol", "MSun"] {
        if let Some(i) = s.find(unit) {
            if i > 0 && s.as_bytes()[i - 1].is_ascii_digit() {
                s.insert(i, ' ');
            }
        }
    }
    s.trim().to_string()
}

#[cfg(test)]
mod tests {
    #[test]
    fn labels_from_file_names() {
        for (stem, label) in [("track_0.7Msun", "0.7 Msun"), ("track_1.0Msun", "1.0 Msun"), ("one_msun", "one msun"), ("track", "track"), ("sun-track", "sun track")] {
            assert_eq!(super::label_of(stem), label);
        }
    }
}
