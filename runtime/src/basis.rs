//! The shape-function families a case selects, and segment-wise assembly of
//! the generated matrix blocks.

use crate::case::{BasisKind, Case, ExpansionMethod, FlapRoot, Kind};
use crate::section::{Segment, Span};
use faer::Mat;
use kernels::{BasisSet, Family, Layout, SegmentMoments, Sink};

/// The expansion of h, θ and the Wagner lag states (eqs. 3-4, 3-5, 3-42).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Basis {
    pub flap: Family,
    pub torsion: Family,
    pub lag: Family,
    /// Bending terms (columns of W).
    pub nw: usize,
    /// Torsion terms (columns of Θ).
    pub nt: usize,
    /// The Galerkin form (EI W⁗, GJ Θ″) rather than Rayleigh–Ritz.
    pub galerkin: bool,
}

impl Basis {
    pub fn for_case(case: &Case) -> Basis {
        let clamped = match case.kind {
            Kind::Wing => true,
            Kind::Rotor { flap, .. } => flap == FlapRoot::Clamped,
        };
        let e = &case.expansion;
        let (flap, torsion, lag) = match (e.method, e.basis, clamped) {
            (ExpansionMethod::Galerkin, _, true) => (
                Family::DuncanCantileverFlap,
                Family::DuncanTorsion,
                Family::R1Legendre,
            ),
            (ExpansionMethod::Galerkin, _, false) => (
                Family::DuncanHingedFlap,
                Family::DuncanTorsion,
                Family::R1Legendre,
            ),
            (_, BasisKind::Monomial, true) => {
                (Family::R2Monomial, Family::R1Monomial, Family::R1Monomial)
            }
            (_, BasisKind::Monomial, false) => {
                (Family::R1Monomial, Family::R1Monomial, Family::R1Monomial)
            }
            (_, BasisKind::Legendre, true) => {
                (Family::R2Legendre, Family::R1Legendre, Family::R1Legendre)
            }
            (_, BasisKind::Legendre, false) => {
                (Family::R1Legendre, Family::R1Legendre, Family::R1Legendre)
            }
        };
        Basis {
            flap,
            torsion,
            lag,
            nw: e.bending_terms,
            nt: e.torsion_terms,
            galerkin: e.method == ExpansionMethod::Galerkin,
        }
    }

    /// The bending functions W (all nw of them), differentiated `derivative` times.
    pub fn flap_factor(&self, derivative: usize) -> Factor {
        Factor {
            family: self.flap,
            count: self.nw,
            derivative,
        }
    }

    /// The torsion functions Θ (all nt of them), differentiated `derivative` times.
    pub fn torsion_factor(&self, derivative: usize) -> Factor {
        Factor {
            family: self.torsion,
            count: self.nt,
            derivative,
        }
    }

    /// The first `count` lag-state functions β (eqs. 3-43, 4-34).
    pub fn lag_factor(&self, count: usize) -> Factor {
        Factor {
            family: self.lag,
            count,
            derivative: 0,
        }
    }

    /// The generated basis set of these families. Every case's basis is one
    /// of them ([`Basis::for_case`]); a hand-made `Basis` with another
    /// combination of families is a programming error.
    pub fn set(&self) -> BasisSet {
        BasisSet::of(self.flap, self.torsion, self.lag).unwrap_or_else(|| {
            panic!(
                "no generated basis set has the families W {:?}, Θ {:?}, β {:?}",
                self.flap, self.torsion, self.lag
            )
        })
    }

    /// Structural degrees of freedom, nw + nt.
    pub fn size(&self) -> usize {
        self.nw + self.nt
    }
}

/// One factor of an integrand: a family, its first `count` functions and a
/// derivative order with respect to x.
#[derive(Clone, Copy, Debug)]
pub struct Factor {
    pub family: Family,
    pub count: usize,
    pub derivative: usize,
}

impl Factor {
    /// The constant 1, for load vectors and scalar integrals.
    pub const ONE: Factor = Factor {
        family: Family::One,
        count: 1,
        derivative: 0,
    };
}

/// Segment integrals of a span from the generated kernels.
pub struct Integrator<'a> {
    pub span: &'a Span,
    moments: Vec<SegmentMoments>,
}

impl<'a> Integrator<'a> {
    pub fn new(span: &'a Span) -> Self {
        let moments = span
            .segments
            .iter()
            .map(|s| SegmentMoments::new(span.x(s.from).max(0.0), span.x(s.to).min(1.0)))
            .collect();
        Integrator { span, moments }
    }

    /// The moments of each segment of the span, in segment order.
    pub fn moments(&self) -> &[SegmentMoments] {
        &self.moments
    }

    /// Adds the generated block `block` (e.g. `kernels::structure::mass_ww`)
    /// into `out`, offset by `at` (the block places itself within the
    /// structural layout: W at 0, Θ at nw, lag functions at 0). `inputs`
    /// gives each segment's inputs; `lag_terms` is the number of lag
    /// functions β.
    pub fn block<I>(
        &self,
        basis: &Basis,
        lag_terms: usize,
        block: BlockFn<I>,
        inputs: &[I],
        out: &mut Mat<f64>,
        at: (usize, usize),
    ) {
        let layout = Layout {
            nw: basis.nw,
            nt: basis.nt,
            ng: lag_terms,
            length: self.span.length(),
        };
        let mut sink = At {
            mat: out,
            row0: at.0,
            col0: at.1,
        };
        block(basis.set(), &layout, &self.moments, inputs, &mut sink);
    }

    /// Adds Σ_segments ∫ w(x) A⁽ᵃ⁾(r) B⁽ᵇ⁾(r)ᵀ dr into `out` at (row0, col0),
    /// derivatives taken with respect to r. `weight` gives, per segment, the
    /// coefficients of w as a polynomial in x (lowest power first). Kernels
    /// are generated for one order of each pair; the other is its transpose.
    /// A generic integral for tests: the assembly uses the typed blocks
    /// ([`Integrator::block`]), which cannot miss a kernel.
    pub fn add(
        &self,
        out: &mut Mat<f64>,
        row0: usize,
        col0: usize,
        a: Factor,
        b: Factor,
        weight: impl Fn(&Segment) -> Vec<f64>,
    ) {
        let l = self.span.length();
        // dr = L dx and d/dr = (1/L) d/dx.
        let scale = l.powi(1 - a.derivative as i32 - b.derivative as i32);
        let transposed =
            kernels::kernel(a.family, a.derivative, b.family, b.derivative, 0).is_none();
        let (p, q) = if transposed { (b, a) } else { (a, b) };
        let mut block = vec![0.0; p.count * q.count];
        for (seg, mom) in self.span.segments.iter().zip(&self.moments) {
            for (k, c) in weight(seg).iter().enumerate() {
                if *c == 0.0 {
                    continue;
                }
                // Every kernel the runtime asks for is listed in the generator's
                // `integrands`; a missing one is a bug of this crate, not of the input.
                let kernel = kernels::kernel(p.family, p.derivative, q.family, q.derivative, k)
                    .unwrap_or_else(|| panic!("kernel {p:?} × {q:?} × x^{k} was not generated"));
                kernel.accumulate(mom, c * scale, p.count, q.count, &mut block, q.count);
            }
        }
        for i in 0..a.count {
            for j in 0..b.count {
                let v = if transposed {
                    block[j * q.count + i]
                } else {
                    block[i * q.count + j]
                };
                out[(row0 + i, col0 + j)] += v;
            }
        }
    }
}

/// A generated block function: (basis set, layout, segment moments,
/// per-segment inputs, where to add).
pub type BlockFn<I> = fn(BasisSet, &Layout, &[SegmentMoments], &[I], &mut dyn Sink);

/// A matrix seen from (row0, col0), as the generated blocks write.
struct At<'m> {
    mat: &'m mut Mat<f64>,
    row0: usize,
    col0: usize,
}

impl Sink for At<'_> {
    fn add(&mut self, i: usize, j: usize, v: f64) {
        self.mat[(self.row0 + i, self.col0 + j)] += v;
    }
}
