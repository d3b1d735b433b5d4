//! Build-time generator of aeroflutter's matrix-assembly kernels.
//!
//! Exact rational polynomial algebra ([`poly`]), the shape-function bases of
//! the theory ([`bases`]), the matrix blocks with their weights, signs and
//! placement ([`integrands`]), the
//! Peters–He radial functions and influence coefficients ([`peters_he`]) and
//! the emitter ([`emit`]) that writes them out as Rust.

pub mod bases;
pub mod emit;
pub mod integrands;
pub mod peters_he;
pub mod poly;

pub use emit::kernels_source;
