//! The compiled half of the Python package `trampedach`: the safe Rust core
//! (not the C ABI) over one-dimensional float64 arrays. Broadcasting,
//! shapes, warnings and records are the Python half's (`trampedach/_grid.py`);
//! `trampedach/_core.pyi` declares what this module defines.
//!
//! Every loop returns its outputs, two counts: points whose arguments were
//! invalid (their outputs are NaN) and points outside the grid (their values
//! are those of the nearest boundary point), and the index of the first
//! invalid point with why, in the Python functions' argument names. Errors
//! that concern the whole call (a grid without q(tau), a bug) raise: a file
//! that cannot be read as the OSError open() would raise, one that does not
//! parse as trampedach.DataError (a ValueError).

use numpy::{IntoPyArray, PyReadonlyArray1};
use pyo3::exceptions::{PyIsADirectoryError, PyOSError, PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use trampedach::{Error, Grid, Interp, Opacity, Relation, Source, Topology};

// The Python half defines the exception, with its documentation; the first
// raise imports it from the package.
pyo3::import_exception!(trampedach, DataError);

/// One grid with one T(tau) relation: immutable, shared by threads.
#[pyclass(frozen, name = "Core", module = "trampedach._core")]
struct Core {
    grid: Grid,
    relation: Relation,
}

/// What one point's evaluation gave.
type Point<const K: usize> = Result<Interp<[f64; K]>, Error>;

/// The outputs of a loop, its two counts, and the first invalid point.
struct Filled<const K: usize> {
    out: [Vec<f64>; K],
    invalid: usize,
    outside: usize,
    /// Index and error of the first invalid point.
    first: Option<(usize, Error)>,
}

/// Evaluates `f` at every point, NaN where the arguments are invalid (or no
/// tau has the temperature asked for); any other error stops the loop.
fn fill<const K: usize>(n: usize, mut f: impl FnMut(usize) -> Point<K>) -> Result<Filled<K>, Error> {
    let mut out: [Vec<f64>; K] = std::array::from_fn(|_| Vec::with_capacity(n));
    let (mut invalid, mut outside, mut first) = (0, 0, None);
    for i in 0..n {
        match f(i) {
            Ok(v) => {
                outside += usize::from(!v.is_inside());
                for (o, x) in out.iter_mut().zip(v.value) {
                    o.push(x);
                }
            }
            Err(e @ (Error::InvalidArgument { .. } | Error::Unphysical { .. } | Error::Subnormal { .. } | Error::NoSolution { .. })) => {
                invalid += 1;
                if first.is_none() {
                    first = Some((i, e));
                }
                out.iter_mut().for_each(|o| o.push(f64::NAN));
            }
            Err(e) => return Err(e),
        }
    }
    Ok(Filled { out, invalid, outside, first })
}

/// An argument's name as the Python functions spell it.
fn py_name(name: &str) -> &str {
    match name {
        "log_g" => "logg",
        "t" => "T",
        other => other,
    }
}

/// Why a point is invalid, in the Python functions' names.
fn point_message(e: &Error) -> String {
    match e {
        // Debug: the shortest text that reads back, with an exponent for big numbers.
        Error::InvalidArgument { name, value, expected } => format!("{} = {value:?}, expected {expected}", py_name(name)),
        // The core's words, with the Python names.
        Error::Unphysical { name, .. } | Error::Subnormal { name, .. } => {
            let text = e.description().to_string();
            let text = text.strip_prefix("invalid argument: ").unwrap_or(&text).to_string();
            text.replacen(name, py_name(name), 1)
        }
        other => other.description().to_string(),
    }
}

/// The library's error as the Python exception its kind calls for, with
/// advice in the words of the Python API.
fn to_py(py: Python<'_>, e: Error) -> PyErr {
    match e {
        Error::UnknownName { .. }
        | Error::InvalidArgument { .. }
        | Error::Unphysical { .. }
        | Error::Subnormal { .. }
        | Error::NullArgument { .. }
        | Error::BlankArgument { .. } => PyValueError::new_err(e.description().to_string()),
        Error::Parse { ref file, line, column, .. } => {
            DataError::new_err((e.description().to_string(), Some(file.to_string()), Some(line), column))
        }
        Error::Io { ref file, .. } => os_error(py, file, &e.description().to_string()),
        Error::NoHopfTable { .. } => DataError::new_err((
            format!(
                "{}; use trampedach.Grid() (the embedded TtauFeH0.dat) or trampedach.Grid(path) of such a file",
                e.description()
            ),
            None::<String>,
            None::<usize>,
            None::<usize>,
        )),
        Error::NoSolarSimulation { .. } => DataError::new_err((e.description().to_string(), None::<String>, None::<usize>, None::<usize>)),
        _ => PyRuntimeError::new_err(e.to_string()),
    }
}

/// A file that cannot be read as the OSError subclass of its errno
/// (FileNotFoundError, PermissionError, IsADirectoryError, ...), with its
/// filename, as open() would raise it.
fn os_error(py: Python<'_>, file: &str, message: &str) -> PyErr {
    let strerror = |code: i32| -> String {
        py.import("os")
            .and_then(|os| os.call_method1("strerror", (code,)))
            .and_then(|s| s.extract())
            .unwrap_or_else(|_| message.to_string())
    };
    if std::path::Path::new(file).is_dir() {
        // EISDIR: open() of a directory for reading.
        return PyIsADirectoryError::new_err((21, strerror(21), file.to_string()));
    }
    match std::fs::File::open(file).err().and_then(|e| e.raw_os_error()) {
        // OSError(errno, strerror, filename) is the subclass of that errno.
        Some(code) => PyOSError::new_err((code, strerror(code), file.to_string())),
        None => PyOSError::new_err(message.to_string()),
    }
}

/// The K outputs as arrays, the two counts, then the index of the first
/// invalid point and why it is invalid (None, None when all are valid).
fn result<'py, const K: usize>(py: Python<'py>, filled: Result<Filled<K>, Error>) -> PyResult<Bound<'py, PyTuple>> {
    let filled = filled.map_err(|e| to_py(py, e))?;
    let mut items: Vec<Bound<'py, PyAny>> = Vec::with_capacity(K + 4);
    for o in filled.out {
        items.push(o.into_pyarray(py).into_any());
    }
    items.push(filled.invalid.into_pyobject(py)?.into_any());
    items.push(filled.outside.into_pyobject(py)?.into_any());
    let (index, why) = match &filled.first {
        Some((i, e)) => (Some(*i), Some(point_message(e))),
        None => (None, None),
    };
    items.push(index.into_pyobject(py)?.into_any());
    items.push(why.into_pyobject(py)?.into_any());
    PyTuple::new(py, items)
}

/// The slices of equal length that a loop runs over.
fn slices<'a, const N: usize>(arrays: [&'a PyReadonlyArray1<'_, f64>; N]) -> PyResult<[&'a [f64]; N]> {
    let mut out: [&[f64]; N] = [&[]; N];
    for (o, a) in out.iter_mut().zip(arrays) {
        *o = a.as_slice()?;
    }
    if out.iter().any(|s| s.len() != out[0].len()) {
        return Err(PyValueError::new_err("arrays of different lengths"));
    }
    Ok(out)
}

#[pymethods]
impl Core {
    /// path: a grid file in the layout of TtauFeH0.dat, "table1" for Table 1
    /// of Paper II (alpha and sigma only), or None for the embedded
    /// TtauFeH0.dat; triangulation: "routine" or "delaunay"; relation: a
    /// T(tau) relation's name.
    #[new]
    #[pyo3(signature = (path=None, triangulation="routine", relation="grid"))]
    fn new(py: Python<'_>, path: Option<&str>, triangulation: &str, relation: &str) -> PyResult<Self> {
        let topology = Topology::from_name(triangulation).map_err(|e| to_py(py, e))?;
        let relation = Relation::from_name(relation).map_err(|e| to_py(py, e))?;
        let grid = py.detach(|| Grid::load(path, topology)).map_err(|e| to_py(py, e))?;
        Ok(Core { grid, relation })
    }

    /// The data source, as the library describes it.
    #[getter]
    fn source(&self) -> String {
        self.grid.source().to_string()
    }

    /// Where the grid came from: ("embedded", None), ("table1", None) or
    /// ("file", the path as given).
    #[getter]
    fn origin(&self) -> (&'static str, Option<String>) {
        match self.grid.source() {
            Source::Embedded => ("embedded", None),
            Source::Table1 => ("table1", None),
            Source::File(p) => ("file", Some(p.to_string())),
            Source::Text(n) => ("text", Some(n.to_string())),
        }
    }

    /// The T(tau) relation's name.
    #[getter]
    fn relation(&self) -> &'static str {
        self.relation.name()
    }

    /// The triangulation's name.
    #[getter]
    fn triangulation(&self) -> &'static str {
        self.grid.topology().name()
    }

    /// (Teff, log g, alpha, sigma_alpha) of the grid's simulations.
    fn nodes(&self) -> Vec<(f64, f64, f64, f64)> {
        self.grid.nodes().iter().map(|n| (n.teff, n.log_g, n.alpha, n.sigma_alpha)).collect()
    }

    fn alpha<'py>(&self, py: Python<'py>, teff: PyReadonlyArray1<'py, f64>, logg: PyReadonlyArray1<'py, f64>) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g] = slices([&teff, &logg])?;
        result(py, py.detach(|| fill(t.len(), |i| self.grid.alpha(t[i], g[i]).map(|v| v.map(|a| [a])))))
    }

    fn sigma_alpha<'py>(&self, py: Python<'py>, teff: PyReadonlyArray1<'py, f64>, logg: PyReadonlyArray1<'py, f64>) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g] = slices([&teff, &logg])?;
        result(py, py.detach(|| fill(t.len(), |i| self.grid.sigma_alpha(t[i], g[i]).map(|v| v.map(|a| [a])))))
    }

    /// 1 outside the grid, 0 inside, NaN for invalid points.
    fn outside<'py>(&self, py: Python<'py>, teff: PyReadonlyArray1<'py, f64>, logg: PyReadonlyArray1<'py, f64>) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g] = slices([&teff, &logg])?;
        result(py, py.detach(|| fill(t.len(), |i| self.grid.alpha(t[i], g[i]).map(|v| { let o = f64::from(u8::from(!v.is_inside())); v.map(|_| [o]) }))))
    }

    fn hopf_q<'py>(&self, py: Python<'py>, teff: PyReadonlyArray1<'py, f64>, logg: PyReadonlyArray1<'py, f64>, tau: PyReadonlyArray1<'py, f64>) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g, x] = slices([&teff, &logg, &tau])?;
        let tt = self.grid.ttau(self.relation);
        result(py, py.detach(|| fill(t.len(), |i| tt.hopf_q(t[i], g[i], x[i]).map(|v| v.map(|h| [h.q, h.dq_dtau])))))
    }

    fn hopf_q2<'py>(&self, py: Python<'py>, teff: PyReadonlyArray1<'py, f64>, logg: PyReadonlyArray1<'py, f64>, tau: PyReadonlyArray1<'py, f64>) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g, x] = slices([&teff, &logg, &tau])?;
        let tt = self.grid.ttau(self.relation);
        result(py, py.detach(|| fill(t.len(), |i| tt.hopf_q2(t[i], g[i], x[i]).map(|v| v.map(|h| [h.q, h.dq_dtau, h.d2q_dtau2])))))
    }

    fn t_of_tau<'py>(&self, py: Python<'py>, teff: PyReadonlyArray1<'py, f64>, logg: PyReadonlyArray1<'py, f64>, tau: PyReadonlyArray1<'py, f64>) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g, x] = slices([&teff, &logg, &tau])?;
        let tt = self.grid.ttau(self.relation);
        result(py, py.detach(|| fill(t.len(), |i| tt.t_of_tau(t[i], g[i], x[i]).map(|v| v.map(|r| [r.t, r.dt_dtau])))))
    }

    fn t_of_tau_d<'py>(&self, py: Python<'py>, teff: PyReadonlyArray1<'py, f64>, logg: PyReadonlyArray1<'py, f64>, tau: PyReadonlyArray1<'py, f64>) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g, x] = slices([&teff, &logg, &tau])?;
        let tt = self.grid.ttau(self.relation);
        result(py, py.detach(|| fill(t.len(), |i| tt.t_of_tau_d(t[i], g[i], x[i]).map(|v| v.map(|r| [r.t, r.dt_dtau, r.dt_dteff, r.dt_dlog_g])))))
    }

    fn tau_of_t<'py>(&self, py: Python<'py>, teff: PyReadonlyArray1<'py, f64>, logg: PyReadonlyArray1<'py, f64>, temp: PyReadonlyArray1<'py, f64>) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g, x] = slices([&teff, &logg, &temp])?;
        let tt = self.grid.ttau(self.relation);
        result(py, py.detach(|| fill(t.len(), |i| tt.tau_of_t(t[i], g[i], x[i]).map(|v| v.map(|r| [r])))))
    }

    fn tau_eff<'py>(&self, py: Python<'py>, teff: PyReadonlyArray1<'py, f64>, logg: PyReadonlyArray1<'py, f64>) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g] = slices([&teff, &logg])?;
        let tt = self.grid.ttau(self.relation);
        result(py, py.detach(|| fill(t.len(), |i| tt.tau_eff(t[i], g[i]).map(|v| v.map(|r| [r])))))
    }

    fn gradr_factor<'py>(&self, py: Python<'py>, teff: PyReadonlyArray1<'py, f64>, logg: PyReadonlyArray1<'py, f64>, tau: PyReadonlyArray1<'py, f64>) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g, x] = slices([&teff, &logg, &tau])?;
        let tt = self.grid.ttau(self.relation);
        result(py, py.detach(|| fill(t.len(), |i| tt.gradr_factor(t[i], g[i], x[i]).map(|v| v.map(|r| [r])))))
    }

    fn photosphere<'py>(
        &self,
        py: Python<'py>,
        teff: PyReadonlyArray1<'py, f64>,
        logg: PyReadonlyArray1<'py, f64>,
        tau: PyReadonlyArray1<'py, f64>,
        kappa: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g, x, k] = slices([&teff, &logg, &tau, &kappa])?;
        let tt = self.grid.ttau(self.relation);
        result(py, py.detach(|| fill(t.len(), |i| tt.photosphere(t[i], g[i], x[i], k[i]).map(|v| v.map(boundary)))))
    }

    /// The atmosphere integrated with the opacity kappa(lnP, lnT) ->
    /// (kappa, dlnkap_dlnP, dlnkap_dlnT), a Python callable (so the loop
    /// holds the GIL). Its exception refuses the state, and is raised as
    /// itself, with attributes lnP and lnT where it was raised, when the
    /// integration cannot get past it. prad_top: P(0) = a T(0)^4/3 at the
    /// top (true, the default) or 0.
    #[pyo3(signature = (teff, logg, tau_base, kappa, tolerance=None, prad_top=true))]
    #[allow(clippy::too_many_arguments)] // one per argument of the Python signature
    fn atmosphere<'py>(
        &self,
        py: Python<'py>,
        teff: PyReadonlyArray1<'py, f64>,
        logg: PyReadonlyArray1<'py, f64>,
        tau_base: PyReadonlyArray1<'py, f64>,
        kappa: Bound<'py, PyAny>,
        tolerance: Option<f64>,
        prad_top: bool,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g, x] = slices([&teff, &logg, &tau_base])?;
        if !kappa.is_callable() {
            return Err(PyTypeError::new_err("kappa must be a callable kappa(lnP, lnT) -> (kappa, dlnkap_dlnP, dlnkap_dlnT)"));
        }
        let atmosphere = self.atmosphere_of(tolerance, prad_top);
        atmospheres(py, t.len(), |lnp, lnt| call_kappa(&kappa, lnp, lnt), |i, kap| atmosphere.base(t[i], g[i], x[i], kap).map(|v| v.map(boundary)))
    }

    /// The atmosphere without partials (TTAU_ATMOSPHERE_P): ln P and ln T
    /// alone, kappa(lnP, lnT) -> kappa, or the three numbers of
    /// `atmosphere`'s kappa, of which only the first is read.
    #[pyo3(signature = (teff, logg, tau_base, kappa, tolerance=None, prad_top=true))]
    #[allow(clippy::too_many_arguments)] // one per argument of the Python signature
    fn atmosphere_p<'py>(
        &self,
        py: Python<'py>,
        teff: PyReadonlyArray1<'py, f64>,
        logg: PyReadonlyArray1<'py, f64>,
        tau_base: PyReadonlyArray1<'py, f64>,
        kappa: Bound<'py, PyAny>,
        tolerance: Option<f64>,
        prad_top: bool,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let [t, g, x] = slices([&teff, &logg, &tau_base])?;
        if !kappa.is_callable() {
            return Err(PyTypeError::new_err("kappa must be a callable kappa(lnP, lnT) -> kappa"));
        }
        let atmosphere = self.atmosphere_of(tolerance, prad_top);
        atmospheres(py, t.len(), |lnp, lnt| call_kappa_only(&kappa, lnp, lnt), |i, kap| atmosphere.base_p(t[i], g[i], x[i], kap).map(|v| v.map(|b| [b.lnp, b.lnt])))
    }
}

impl Core {
    /// This relation's atmosphere with the call's settings.
    fn atmosphere_of(&self, tolerance: Option<f64>, prad_top: bool) -> trampedach::Atmosphere<'_> {
        let atmosphere = self.grid.ttau(self.relation).atmosphere().radiation_at_top(prad_top);
        match tolerance {
            Some(tol) => atmosphere.tolerance(tol),
            None => atmosphere,
        }
    }
}

/// Every point's atmosphere, `point(i, kap)`, with `kap` the Python
/// callable's answers through `kappa`. A Python exception of kappa is a
/// point's failure only if the integration failed on it (the library gets
/// past some refused states: a first guess, a trial stage); the first such
/// stands, raised as itself.
fn atmospheres<'py, K, const N: usize>(
    py: Python<'py>,
    n: usize,
    kappa: impl Fn(f64, f64) -> PyResult<K>,
    mut point: impl FnMut(usize, &mut dyn FnMut(f64, f64) -> Result<K, trampedach::OpacityError>) -> Point<N>,
) -> PyResult<Bound<'py, PyTuple>> {
    let mut failure: Option<(PyErr, f64, f64)> = None;
    let filled = fill(n, |i| {
        let mut raised = None;
        let p = point(i, &mut |lnp, lnt| {
            kappa(lnp, lnt).map_err(|e| {
                raised = Some((e, lnp, lnt));
                1
            })
        });
        if matches!(p, Err(Error::Opacity { .. })) && failure.is_none() {
            failure = raised;
        }
        p
    });
    reraise(py, failure)?;
    result(py, filled)
}

/// The exception kappa raised, if it did, with where: attributes lnP and
/// lnT, and a note.
fn reraise(py: Python<'_>, raised: Option<(PyErr, f64, f64)>) -> PyResult<()> {
    let Some((e, lnp, lnt)) = raised else { return Ok(()) };
    let value = e.value(py);
    let _ = value.setattr("lnP", lnp);
    let _ = value.setattr("lnT", lnt);
    if value.hasattr("add_note").unwrap_or(false) {
        let _ = value.call_method1("add_note", (format!("raised by kappa at ln P = {lnp}, ln T = {lnt} (trampedach.atmosphere)"),));
    }
    Err(e)
}

/// kappa(lnP, lnT) as a number: a float, or the first of three numbers (the
/// derivatives are not read); or the exception it raised, or why its return
/// value is neither.
fn call_kappa_only(kappa: &Bound<'_, PyAny>, lnp: f64, lnt: f64) -> PyResult<f64> {
    let r = kappa.call1((lnp, lnt))?;
    let k: f64 = match r.extract::<f64>() {
        Ok(k) => k,
        Err(_) => r
            .extract::<(f64, f64, f64)>()
            .map(|t| t.0)
            .map_err(|_| PyTypeError::new_err(format!("kappa(lnP, lnT) must return a number (or the three numbers kappa, dlnkap_dlnP, dlnkap_dlnT), not {r}")))?,
    };
    if !(k.is_finite() && k > 0.0) {
        return Err(PyValueError::new_err(format!("kappa(lnP, lnT) returned kappa = {k}: kappa must be finite and > 0")));
    }
    Ok(k)
}

/// kappa(lnP, lnT) as an Opacity, or the exception it raised (or why its
/// return value is not three numbers).
fn call_kappa(kappa: &Bound<'_, PyAny>, lnp: f64, lnt: f64) -> PyResult<Opacity> {
    let r = kappa.call1((lnp, lnt))?;
    let (k, dp, dt): (f64, f64, f64) = r
        .extract()
        .map_err(|_| PyTypeError::new_err(format!("kappa(lnP, lnT) must return three numbers (kappa, dlnkap_dlnP, dlnkap_dlnT), not {r}")))?;
    if !(k.is_finite() && k > 0.0 && dp.is_finite() && dt.is_finite()) {
        return Err(PyValueError::new_err(format!("kappa(lnP, lnT) returned ({k}, {dp}, {dt}): kappa must be finite and > 0, its derivatives finite")));
    }
    Ok(Opacity { kappa: k, dlnkap_dlnp: dp, dlnkap_dlnt: dt })
}

/// lnP, lnT and the five partials, in the C routine's order.
fn boundary(b: trampedach::AtmosphereBase) -> [f64; 7] {
    [b.lnp, b.lnt, b.dlnp_dlnteff, b.dlnp_dlng, b.dlnp_dlnkap, b.dlnt_dlnteff, b.dlnt_dlng]
}

/// The library's version, "major.minor.patch".
#[pyfunction]
fn version() -> &'static str {
    env!("CARGO_PKG_VERSION")
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Core>()?;
    m.add("RELATIONS", PyTuple::new(m.py(), Relation::NAMES)?)?;
    m.add("TRIANGULATIONS", PyTuple::new(m.py(), Topology::NAMES)?)?;
    m.add_function(wrap_pyfunction!(version, m)?)?;
    Ok(())
}
