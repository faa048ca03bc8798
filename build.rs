//! Gives the shared library its versioned SONAME (libtrampedach.so.0 while the
//! version is 0.x; libtrampedach_ilp64.so.0 for the ILP64 build), so that
//! programs linked against an installed copy find it by that name.
//! The C header is not generated here: it is committed, and `make header`
//! regenerates it with cbindgen (so a plain `cargo build` needs nothing else).

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let elf = matches!(os.as_str(), "linux" | "freebsd" | "netbsd" | "openbsd" | "dragonfly" | "android");
    if elf {
        let major = std::env::var("CARGO_PKG_VERSION_MAJOR").unwrap_or_else(|_| "0".into());
        let name = if std::env::var_os("CARGO_FEATURE_ILP64").is_some() { "trampedach_ilp64" } else { "trampedach" };
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,lib{name}.so.{major}");
    }
}
