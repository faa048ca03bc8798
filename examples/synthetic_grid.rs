//! Writes a SYNTHETIC grid file in the layout of TtauFeH0.dat (for tests and
//! demonstrations only; its q(tau) is a closed form, not the paper's data).
//!
//!     cargo run --example synthetic_grid -- linear > target/synthetic_linear.dat
//!     cargo run --example synthetic_grid -- curved > target/synthetic_curved.dat
//!
//! See tests/common/synthetic.rs for the forms.

#[path = "../tests/common/synthetic.rs"]
mod synthetic;

fn main() {
    let arg = std::env::args().nth(1).unwrap_or_default();
    let form = match arg.as_str() {
        "linear" => synthetic::Form::Linear,
        "curved" => synthetic::Form::Curved,
        _ => {
            eprintln!("usage: synthetic_grid linear|curved > FILE");
            std::process::exit(2);
        }
    };
    print!("{}", synthetic::grid_text(form, synthetic::Alpha::Table1));
}
