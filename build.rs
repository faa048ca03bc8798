//! Generates the C header from the exports in src/ffi.rs with cbindgen, into
//! OUT_DIR. The committed include/trampedach.h must equal it: the test
//! tests/header.rs compares them (`make header` refreshes the committed copy).

fn main() {
    let crate_dir = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let out_dir = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    println!("cargo:rerun-if-changed=src");
    println!("cargo:rerun-if-changed=cbindgen.toml");
    let config = cbindgen::Config::from_file(format!("{crate_dir}/cbindgen.toml")).expect("cbindgen.toml");
    cbindgen::generate_with_config(&crate_dir, config)
        .expect("cbindgen could not generate the header")
        .write_to_file(format!("{out_dir}/trampedach.h"));
}
