//! Writes a SYNTHETIC grid file in the layout of TtauFeH0.dat (for tests and
//! demonstrations only; its q(tau) is a closed form, not the paper's data).
//!
//!     cargo run --example synthetic_grid -- linear > target/synthetic_linear.dat
//!     cargo run --example synthetic_grid -- curved > target/synthetic_curved.dat
//!     cargo run --example synthetic_grid -- curved nonuniform > target/synthetic_nonuniform.dat
//!
//! The second argument chooses the log10 tau grid: `uniform` (0.1 dex, the
//! default) or `nonuniform` (irregular steps; the real file's are uniform).
//!
//! See tests/common/synthetic.rs for the forms.

#[path = "../tests/common/synthetic.rs"]
mod synthetic;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = || -> ! {
        eprintln!("usage: synthetic_grid linear|curved [uniform|nonuniform] > FILE");
        std::process::exit(2);
    };
    let form = match args.first().map(String::as_str) {
        Some("linear") => synthetic::Form::Linear,
        Some("curved") => synthetic::Form::Curved,
        _ => usage(),
    };
    let depths = match args.get(1).map(String::as_str) {
        None | Some("uniform") => synthetic::Depths::Uniform,
        Some("nonuniform") => synthetic::Depths::NonUniform,
        _ => usage(),
    };
    if args.len() > 2 {
        usage();
    }
    print!("{}", synthetic::grid_text_on(form, synthetic::Alpha::Table1, depths));
}
