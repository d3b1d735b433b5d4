//! A flutter point of a design loop (`aeroflutter.flutter_point`): the
//! certified point by a direct solve, or the full analysis's, with how it
//! was obtained and what the next point of a study starts from.

use super::Flutter;
use aeroflutter::case::Case;
use aeroflutter::design::{Anchor, DesignPoint as Solved, Obtained};
use pyo3::prelude::*;

/// A flutter point of a design loop: pass it as `start=` of the next
/// `aeroflutter.flutter_point` of a study.
#[pyclass(module = "aeroflutter", frozen)]
pub struct DesignPoint {
    /// "certified" (the direct solve, backed by a coarse sweep) or "full".
    #[pyo3(get)]
    obtained: String,
    /// Why the full analysis ran (None where certified).
    #[pyo3(get)]
    fallback: Option<String>,
    /// Dense eigen solves of Newton's method on the flutter condition.
    #[pyo3(get)]
    newton_solves: usize,
    /// Eigen solves of the coarse sweep (certified) or the full one.
    #[pyo3(get)]
    sweep_solves: usize,
    /// The analysis behind it: the coarse sweep's with the certified point
    /// as its flutter point, or the full analysis.
    #[pyo3(get)]
    analysis: Py<Flutter>,
    pub(crate) anchor: Option<Anchor>,
}

impl DesignPoint {
    pub fn new(py: Python<'_>, case: Case, p: Solved) -> PyResult<DesignPoint> {
        let fallback = match &p.obtained {
            Obtained::Certified => None,
            Obtained::Full { reason } => Some(reason.to_string()),
        };
        Ok(DesignPoint {
            obtained: p.obtained.name().to_string(),
            fallback,
            newton_solves: p.newton_solves,
            sweep_solves: p.sweep_solves,
            analysis: Py::new(py, Flutter::new(py, case, p.analysis)?)?,
            anchor: p.anchor,
        })
    }
}

#[pymethods]
impl DesignPoint {
    /// The flutter boundary: the first flutter point, or None.
    #[getter]
    fn boundary(&self, py: Python<'_>) -> PyResult<Option<Py<PyAny>>> {
        let b = self.analysis.bind(py).getattr("boundary")?;
        Ok((!b.is_none()).then(|| b.unbind()))
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let b = self.analysis.bind(py).getattr("boundary")?.repr()?;
        Ok(format!("DesignPoint({b}, {})", self.obtained))
    }
}
