//! The state-space form of a time-domain theory (eqs. 3-71..3-74,
//! 3-128..3-130, 3-171..3-173):
//!   M q̈ + C q̇ + K q + D z = 0                      (structure with loads)
//!   M_z q̈ + C_z q̇ + K_z q + E_z ż + G_z z = 0      (aerodynamic states z)
//! (lag states B₁, B₂ for Wagner, inflow states for the inflow models). With
//! x = [q, q̇, z] and q̈ eliminated from the second line,
//!   A = [ 0 I 0 ; −M⁻¹K −M⁻¹C −M⁻¹D ; E_z⁻¹(M_z M⁻¹K − K_z)  E_z⁻¹(M_z M⁻¹C − C_z)  E_z⁻¹(M_z M⁻¹D − G_z) ].

use crate::error::AnalysisError;
use crate::linalg;
use faer::Mat;

/// A state-space aeroelastic model at one flight condition.
#[derive(Clone, Debug)]
pub struct StateSpace {
    pub m: Mat<f64>,
    pub c: Mat<f64>,
    pub k: Mat<f64>,
    pub d: Mat<f64>,
    pub mz: Mat<f64>,
    pub cz: Mat<f64>,
    pub kz: Mat<f64>,
    pub ez: Mat<f64>,
    pub gz: Mat<f64>,
}

impl StateSpace {
    /// The first-order system matrix A of ẋ = A x.
    pub fn system_matrix(&self) -> Result<Mat<f64>, AnalysisError> {
        let n = self.m.nrows();
        let nz = self.ez.nrows();
        let singular =
            |what: &str, e: linalg::LinalgError| AnalysisError(format!("{what} is singular ({e})"));
        let minv = |b: &Mat<f64>| {
            linalg::solve_real(self.m.as_ref(), b.as_ref())
                .map_err(|e| singular("the mass matrix", e))
        };
        let mk = minv(&self.k)?;
        let mc = minv(&self.c)?;
        let md = if nz > 0 {
            minv(&self.d)?
        } else {
            Mat::zeros(n, 0)
        };
        let mut a = Mat::<f64>::zeros(2 * n + nz, 2 * n + nz);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
            for j in 0..n {
                a[(n + i, j)] = -mk[(i, j)];
                a[(n + i, n + j)] = -mc[(i, j)];
            }
            for j in 0..nz {
                a[(n + i, 2 * n + j)] = -md[(i, j)];
            }
        }
        if nz > 0 {
            let diff = |x: &Mat<f64>, y: &Mat<f64>| {
                let p = linalg::product(self.mz.as_ref(), x.as_ref());
                Mat::<f64>::from_fn(nz, x.ncols(), |i, j| p[(i, j)] - y[(i, j)])
            };
            let (rk, rc, rd) = (
                diff(&mk, &self.kz),
                diff(&mc, &self.cz),
                diff(&md, &self.gz),
            );
            let ez = |b: &Mat<f64>| {
                linalg::solve_real(self.ez.as_ref(), b.as_ref())
                    .map_err(|e| singular("the aerodynamic-state matrix E_z", e))
            };
            let (zk, zc, zd) = (ez(&rk)?, ez(&rc)?, ez(&rd)?);
            for i in 0..nz {
                for j in 0..n {
                    a[(2 * n + i, j)] = zk[(i, j)];
                    a[(2 * n + i, n + j)] = zc[(i, j)];
                }
                for j in 0..nz {
                    a[(2 * n + i, 2 * n + j)] = zd[(i, j)];
                }
            }
        }
        Ok(a)
    }

    /// The static aeroelastic stiffness K − D G_z⁻¹ K_z (the states at rest):
    /// a real root of A crosses zero where it becomes singular (divergence).
    pub fn static_stiffness(&self) -> Result<Mat<f64>, AnalysisError> {
        let n = self.k.nrows();
        if self.gz.nrows() == 0 {
            return Ok(self.k.clone());
        }
        let z = linalg::solve_real(self.gz.as_ref(), self.kz.as_ref()).map_err(|e| {
            AnalysisError(format!(
                "the aerodynamic-state matrix G_z is singular ({e})"
            ))
        })?;
        let dz = linalg::product(self.d.as_ref(), z.as_ref());
        Ok(Mat::from_fn(n, n, |i, j| self.k[(i, j)] - dz[(i, j)]))
    }
}
