//! The committed C header and Fortran module are true to the Rust exports.

use std::path::Path;

const FRESH: &str = include_str!(concat!(env!("OUT_DIR"), "/trampedach.h"));

fn repo(path: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Exported function names in the header, in order.
fn header_functions(header: &str) -> Vec<String> {
    header
        .lines()
        .filter(|l| l.starts_with("void "))
        .map(|l| l["void ".len()..l.find('(').unwrap()].to_string())
        .collect()
}

#[test]
fn committed_header_is_what_cbindgen_generates() {
    let committed = repo("include/trampedach.h");
    if committed != FRESH {
        if std::env::var_os("TRAMPEDACH_BLESS").is_some() {
            std::fs::write(Path::new(env!("CARGO_MANIFEST_DIR")).join("include/trampedach.h"), FRESH).unwrap();
            return;
        }
        panic!("include/trampedach.h is stale: run `make header` and commit it");
    }
}

#[test]
fn header_declares_every_required_symbol_with_documentation() {
    let names = header_functions(FRESH);
    for required in [
        "alpha_interp_", "hopf_q_", "tau_of_t_", "tau_of_T_", "t_of_tau_", "alpha_sigma_", "ttau_init_", "ttau_errmsg_",
        "alpha_interp__", "hopf_q__", "tau_of_t__", "t_of_tau__", "alpha_sigma__", "ttau_init__", "ttau_errmsg__",
        "ttau_init_c", "ttau_errmsg_c", "hopf_q_vec_", "hopf_q_vec__", "ttau_load_count_",
        "alpha_interp_d_", "alpha_interp_d__", "t_of_tau_d_", "t_of_tau_d__", "ttau_set_relation_", "ttau_set_relation__", "ttau_set_relation_c",
    ] {
        assert!(names.iter().any(|n| n == required), "{required} missing from the header");
    }
    // Every prototype is preceded by its comment.
    let lines: Vec<&str> = FRESH.lines().collect();
    for (i, l) in lines.iter().enumerate() {
        if l.starts_with("void ") {
            assert_eq!(lines[i - 1].trim(), "*/", "no documentation before {l}");
        }
    }
}

#[test]
fn fortran_module_constants_equal_the_rust_codes() {
    use trampedach::error::*;
    let module = repo("fortran/trampedach.f90").to_lowercase();
    for (name, value) in [
        ("ttau_ok", IERR_OK),
        ("ttau_outside", IERR_OUTSIDE),
        ("ttau_invalid", IERR_INVALID),
        ("ttau_no_data", IERR_NO_DATA),
        ("ttau_no_solution", IERR_NO_SOLUTION),
        ("ttau_already_loaded", IERR_ALREADY_LOADED),
        ("ttau_internal", IERR_INTERNAL),
    ] {
        let decl = format!(":: {name} = {value}");
        assert!(module.contains(&decl), "fortran/trampedach.f90 lacks `{decl}`");
    }
}

#[test]
fn fortran_module_binds_every_primary_export() {
    let module = repo("fortran/trampedach.f90");
    for name in header_functions(FRESH) {
        // Aliases (tau_of_T_ and the double-underscore names) and the routines
        // with a hidden length (served by the module procedures over the _c
        // variants) have no interface of their own.
        if name.ends_with("__") || ["tau_of_T_", "ttau_init_", "ttau_errmsg_", "ttau_set_relation_"].contains(&name.as_str()) {
            continue;
        }
        assert!(module.contains(&format!("name='{name}'")), "no bind(C, name='{name}') interface in the module");
    }
}

#[test]
fn readme_documents_every_primary_export_and_code() {
    let readme = repo("README.md");
    for name in ["ALPHA_INTERP", "ALPHA_SIGMA", "HOPF_Q", "HOPF_Q_VEC", "TTAU_LOAD_COUNT", "ALPHA_INTERP_D", "T_OF_TAU_D", "TTAU_SET_RELATION", "T_OF_TAU", "TAU_OF_T", "TTAU_INIT", "TTAU_ERRMSG"] {
        assert!(readme.contains(&format!("CALL {name}(")), "README lacks CALL {name}(");
    }
    for code in ["| `0` |", "| `1` |", "| `-1` |", "| `-2` |", "| `-3` |", "| `-4` |", "| `-5` |"] {
        assert!(readme.contains(code), "README IERR table lacks {code}");
    }
}
