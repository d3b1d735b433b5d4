//! aeroflutter: flutter boundaries of fixed wings and rotary wings.
//!
//! Data flows one way, one stage per module:
//! 1. [`case`]: a case file read and validated (HAWC2 import, schema, templates);
//! 2. [`model`]: its structure (basis, sections, matrices, natural modes) at
//!    each operating point of the sweep, with the steady flow there (BEM);
//! 3. [`aero`]: one theory's aerodynamic model, and [`solver`]: one solver,
//!    paired into a [`flutter::problem::FlutterProblem`];
//! 4. [`flutter`]: the executor (tracked roots, refined flutter and divergence
//!    points, a verdict), [`sensitivity`] on the same problem, [`design`]
//!    (a certified flutter point by a direct solve, continued across a
//!    study) and [`parameter_sweep`] over many cases;
//! 5. [`report`]: tables, JSON, CSV and plots.

pub mod aero;
pub mod case;
pub mod design;
pub mod error;
pub mod flutter;
pub mod linalg;
pub mod model;
pub mod parameter_sweep;
pub mod report;
pub mod sensitivity;
pub mod solver;
pub mod units;
