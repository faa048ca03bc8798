//! The committed C header, the Fortran module and the README agree with the
//! library. The header is cbindgen's (from src/ffi.rs; `make test` checks it
//! is fresh), so it is the one list of exported names these tests read.

use std::path::Path;

fn repo(path: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// A function of the header: its name, its documentation, and whether it is
/// an alias (and of what).
struct Function {
    name: String,
    doc: String,
    alias_of: Option<String>,
}

fn functions(header: &str) -> Vec<Function> {
    let lines: Vec<&str> = header.lines().collect();
    let mut out = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        // Declarations start with their return type: void, size_t or const char *.
        let Some(rest) = ["void ", "size_t ", "const char *"].iter().find_map(|t| l.strip_prefix(t)) else { continue };
        let Some(open) = rest.find('(') else { continue };
        let name = rest[..open].to_string();
        assert_eq!(lines[i - 1].trim(), "*/", "no documentation before {name}");
        let start = (0..i).rev().find(|&k| lines[k].starts_with("/*")).unwrap();
        let doc = lines[start + 1..i - 1].join("\n");
        let alias_of = doc.trim().strip_prefix("Alias of `").map(|r| r[..r.find('`').unwrap()].to_string());
        out.push(Function { name, doc, alias_of });
    }
    out
}

fn header() -> Vec<Function> {
    functions(&repo("include/trampedach.h"))
}

/// The primary routines with a Fortran name (`hopf_q_`), in header order.
fn fortran_routines() -> Vec<String> {
    header().into_iter().filter(|f| f.alias_of.is_none() && f.name.ends_with('_')).map(|f| f.name).collect()
}

#[test]
fn every_routine_has_its_three_names() {
    let fs = header();
    let names: Vec<&str> = fs.iter().map(|f| f.name.as_str()).collect();
    assert!(fs.len() > 60, "{} functions", fs.len());
    for r in fortran_routines() {
        let base = r.trim_end_matches('_');
        // g77 / -fsecond-underscore spelling of a name with an underscore in it.
        assert!(names.contains(&format!("{r}_").as_str()), "no {r}_ for {r}");
        let c_name = format!("trampedach_{}", base.strip_prefix("ttau_").unwrap_or(base));
        let hidden_length = fs.iter().any(|f| f.name == r && f.doc.contains("hidden"));
        if !hidden_length {
            assert!(names.contains(&c_name.as_str()), "no C name {c_name} for {r}");
        }
    }
    // Every alias names a function of the header.
    for f in &fs {
        if let Some(of) = &f.alias_of {
            assert!(names.contains(&of.as_str()), "{} aliases unknown {of}", f.name);
        }
    }
    assert!(names.contains(&"tau_of_T_"), "the literal spelling of TAU_OF_T");
}

/// The header is for C readers: no Rust doc links (`[`NAME`]`) in its comments.
#[test]
fn header_comments_have_no_rust_doc_links() {
    let h = repo("include/trampedach.h");
    let links: Vec<&str> = h.lines().filter(|l| l.contains("[`")).collect();
    assert!(links.is_empty(), "Rust doc links in the header: {links:?}");
}

#[test]
fn header_has_the_version_macros_of_the_crate() {
    let h = repo("include/trampedach.h");
    let v: Vec<&str> = env!("CARGO_PKG_VERSION").split('.').collect();
    for (name, value) in [("MAJOR", v[0]), ("MINOR", v[1]), ("PATCH", v[2])] {
        assert!(h.contains(&format!("#define TRAMPEDACH_VERSION_{name} {value}\n")), "TRAMPEDACH_VERSION_{name}");
    }
    assert!(h.contains(&format!("#define TRAMPEDACH_VERSION_STRING \"{}\"\n", env!("CARGO_PKG_VERSION"))), "TRAMPEDACH_VERSION_STRING");
    // C89-clean: no // comments outside URLs.
    for l in h.lines() {
        assert!(!l.replace("://", "").contains("//"), "C++ comment in the header: {l}");
    }
}

#[test]
fn fortran_module_constants_equal_the_rust_codes() {
    use trampedach::error::*;
    let module = repo("fortran/trampedach.F90").to_lowercase();
    let header = repo("include/trampedach.h");
    for (name, value) in [
        ("ok", IERR_OK),
        ("outside", IERR_OUTSIDE),
        ("invalid", IERR_INVALID),
        ("no_data", IERR_NO_DATA),
        ("no_solution", IERR_NO_SOLUTION),
        ("already_loaded", IERR_ALREADY_LOADED),
        ("internal", IERR_INTERNAL),
        ("opacity", IERR_OPACITY),
    ] {
        let decl = format!(":: ttau_{name} = {value}");
        assert!(module.contains(&decl), "fortran/trampedach.F90 lacks `{decl}`");
        let define = format!("#define TRAMPEDACH_IERR_{} {value}\n", name.to_uppercase());
        assert!(header.contains(&define), "header lacks `{define}`");
    }
    assert_eq!(IERR_CODES.len(), 8, "a new code needs its line here");
    let max = trampedach::ffi::ERRMSG_MAX;
    assert!(module.contains(&format!(":: ttau_errmsg_max = {max}\n")), "module's ttau_errmsg_max");
    assert!(header.contains(&format!("#define TRAMPEDACH_ERRMSG_MAX {max}\n")), "header's TRAMPEDACH_ERRMSG_MAX");
}

/// The physical window: the same bounds in the core, the header and the module.
#[test]
fn the_window_is_the_same_in_header_and_module() {
    use trampedach::error::*;
    let module = repo("fortran/trampedach.F90").to_lowercase();
    let header = repo("include/trampedach.h");
    let number = |text: &str, key: &str| -> f64 {
        let at = text.find(key).unwrap_or_else(|| panic!("no {key}")) + key.len();
        let token: String = text[at..].trim_start().chars().take_while(|c| !c.is_whitespace() && *c != ',').collect();
        token.replace('d', "e").parse().unwrap_or_else(|_| panic!("{key}: '{token}'"))
    };
    for (name, value) in [("teff_min", TEFF_MIN), ("teff_max", TEFF_MAX), ("log_g_min", LOG_G_MIN), ("log_g_max", LOG_G_MAX), ("tau_min", TAU_MIN), ("tau_max", TAU_MAX)] {
        assert_eq!(number(&module, &format!("ttau_{name} =")), value, "module's ttau_{name}");
        assert_eq!(number(&header, &format!("#define TRAMPEDACH_{} ", name.to_uppercase())), value, "header's TRAMPEDACH_{}", name.to_uppercase());
    }
}

#[test]
fn fortran_module_binds_every_routine() {
    let module = repo("fortran/trampedach.F90");
    for name in fortran_routines() {
        // Routines with a hidden CHARACTER length are served by module
        // procedures over their explicit-length variants.
        let bound = module.contains(&format!("name='{name}'"));
        let wrapped = module.contains(&format!("subroutine {}(", name.trim_end_matches('_')));
        assert!(bound || wrapped, "no interface for {name} in the module");
    }
}

#[test]
fn readme_documents_every_routine_and_code() {
    let readme = repo("README.md");
    for name in fortran_routines() {
        let call = format!("CALL {}(", name.trim_end_matches('_').to_uppercase());
        assert!(readme.contains(&call), "README lacks {call}");
    }
    for code in trampedach::error::IERR_CODES {
        assert!(readme.contains(&format!("| `{code}` |")), "README IERR table lacks {code}");
    }
}

/// TTAU_SET_ATMOSPHERE(TOL, PRAD_TOP, IERR): a double and two INTEGERs, in
/// that order, in the header (all three names) and in the Fortran module.
#[test]
fn the_atmosphere_setter_has_one_signature_everywhere() {
    let header = repo("include/trampedach.h").replace('\n', " ");
    let squeeze = |s: &str| s.split_whitespace().collect::<Vec<_>>().join(" ");
    let header = squeeze(&header);
    for name in ["ttau_set_atmosphere_", "ttau_set_atmosphere__", "trampedach_set_atmosphere"] {
        let decl = format!("void {name}(const double *tol, const trampedach_int *prad_top, trampedach_int *ierr);");
        assert!(header.contains(&decl), "header lacks `{decl}`");
    }
    let module = squeeze(&repo("fortran/trampedach.F90"));
    for line in [
        "subroutine ttau_set_atmosphere(tol, prad_top, ierr) bind(C, name='ttau_set_atmosphere_')",
        "real(c_double), intent(in) :: tol",
        "integer(ttau_int), intent(in) :: prad_top",
    ] {
        assert!(module.contains(line), "fortran/trampedach.F90 lacks `{line}`");
    }
    assert!(module.contains("public :: ttau_atmosphere, ttau_atmosphere_profile, ttau_photosphere, ttau_kap_fn, ttau_set_atmosphere"));
}
