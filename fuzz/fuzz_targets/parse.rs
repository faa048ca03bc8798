//! The data-file parser on arbitrary bytes: never a panic; a grid it accepts
//! can be evaluated anywhere without a panic and with honest outputs.
#![no_main]

use libfuzzer_sys::fuzz_target;
use trampedach::Grid;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(grid) = Grid::parse(text, "fuzz") else { return };
    assert!(grid.nodes().len() >= 3);
    for node in grid.nodes() {
        let a = grid.alpha(node.teff, node.log_g).unwrap();
        assert_eq!(a.value, node.alpha, "a node returns its own alpha");
        for tau in [1e-300, 1e-3, 0.5, 10.0, 1e300] {
            let h = grid.hopf_q(node.teff, node.log_g, tau).unwrap();
            assert!(h.value.q.is_finite() && h.value.dq_dtau.is_finite());
            if let Ok(t) = grid.t_of_tau(node.teff, node.log_g, tau) {
                if let Ok(back) = grid.tau_of_t(node.teff, node.log_g, t.value.t) {
                    assert!(back.value > 0.0 && back.value.is_finite());
                }
            }
        }
    }
});
