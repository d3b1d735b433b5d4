//! Forward-mode numbers for the section coefficients: the one expression of
//! [`section_coefficients`](super::section_coefficients) evaluated on
//! [`Real`] numbers — plain f64 and c64 for the loads, [`RealDual`] and
//! [`ComplexDual`] (a value and its derivative along one input) for their
//! exact derivatives.

use faer::c64;
use std::ops::{Add, Mul, Neg, Sub};

/// A real number type and the complex type it makes, with the mixed
/// operations of the strip loads' expression.
pub trait Real:
    Copy
    + From<f64>
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
    + Mul<Self::Complex, Output = Self::Complex>
    + Add<Self::Complex, Output = Self::Complex>
{
    type Complex: Copy
        + Add<Output = Self::Complex>
        + Mul<Output = Self::Complex>
        + Mul<Self, Output = Self::Complex>
        + Add<Self, Output = Self::Complex>;

    /// The imaginary unit.
    fn i() -> Self::Complex;
}

impl Real for f64 {
    type Complex = c64;

    fn i() -> c64 {
        c64::new(0.0, 1.0)
    }
}

/// A real value and its derivative along one input.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RealDual {
    pub v: f64,
    pub d: f64,
}

/// A complex value and its derivative along one input.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComplexDual {
    pub v: c64,
    pub d: c64,
}

impl RealDual {
    pub fn new(v: f64, d: f64) -> RealDual {
        RealDual { v, d }
    }
}

impl From<f64> for RealDual {
    fn from(v: f64) -> RealDual {
        RealDual { v, d: 0.0 }
    }
}

impl Add for RealDual {
    type Output = RealDual;
    fn add(self, o: RealDual) -> RealDual {
        RealDual::new(self.v + o.v, self.d + o.d)
    }
}

impl Sub for RealDual {
    type Output = RealDual;
    fn sub(self, o: RealDual) -> RealDual {
        RealDual::new(self.v - o.v, self.d - o.d)
    }
}

impl Mul for RealDual {
    type Output = RealDual;
    fn mul(self, o: RealDual) -> RealDual {
        RealDual::new(self.v * o.v, self.d * o.v + self.v * o.d)
    }
}

impl Neg for RealDual {
    type Output = RealDual;
    fn neg(self) -> RealDual {
        RealDual::new(-self.v, -self.d)
    }
}

impl Mul<ComplexDual> for RealDual {
    type Output = ComplexDual;
    fn mul(self, o: ComplexDual) -> ComplexDual {
        ComplexDual {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
        }
    }
}

impl Add<ComplexDual> for RealDual {
    type Output = ComplexDual;
    fn add(self, o: ComplexDual) -> ComplexDual {
        ComplexDual {
            v: self.v + o.v,
            d: self.d + o.d,
        }
    }
}

impl Add for ComplexDual {
    type Output = ComplexDual;
    fn add(self, o: ComplexDual) -> ComplexDual {
        ComplexDual {
            v: self.v + o.v,
            d: self.d + o.d,
        }
    }
}

impl Mul for ComplexDual {
    type Output = ComplexDual;
    fn mul(self, o: ComplexDual) -> ComplexDual {
        ComplexDual {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
        }
    }
}

impl Mul<RealDual> for ComplexDual {
    type Output = ComplexDual;
    fn mul(self, o: RealDual) -> ComplexDual {
        o * self
    }
}

impl Add<RealDual> for ComplexDual {
    type Output = ComplexDual;
    fn add(self, o: RealDual) -> ComplexDual {
        o + self
    }
}

impl Real for RealDual {
    type Complex = ComplexDual;

    fn i() -> ComplexDual {
        ComplexDual {
            v: c64::new(0.0, 1.0),
            d: c64::new(0.0, 0.0),
        }
    }
}
