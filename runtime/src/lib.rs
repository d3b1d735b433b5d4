//! aeroflutter: flutter boundaries of fixed wings and rotary wings.
//!
//! Data flows one way: a [`case::Case`] and its validated settings → a
//! [`problem::FlutterProblem`] (the structure along the sweep's
//! [`operating`] points, one theory, one solver) → structural matrices
//! ([`structure`], from the generated kernels) and an aerodynamic model
//! ([`aero`]) → a solver at each sweep point ([`solver`]) → the executor
//! ([`flutter`]: tracked roots, refined flutter and divergence points, a
//! verdict) → reports ([`report`]).

pub mod aero;
pub mod basis;
pub mod bem;
pub mod case;
pub mod error;
pub mod fan;
pub mod flutter;
pub mod hawc2;
pub mod input_file;
pub mod linalg;
pub mod modal;
pub mod model;
pub mod modes;
pub mod operating;
pub mod parameter_sweep;
pub mod problem;
pub mod quadrature;
pub mod report;
pub mod schema;
pub mod section;
pub mod sensitivity;
pub mod solver;
pub mod structure;
pub mod templates;
pub mod tracking;
