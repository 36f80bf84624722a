//! Fixed-width lanes of f64 for evaluating N contacts at once. Every operation is element-wise
//! IEEE arithmetic (no fused multiply–add, no reassociation), so a contact gives bit-identical
//! results whichever lane it sits in and whatever the lane width; the loops compile to SIMD where
//! the target allows.

// Index loops over lanes are deliberate: they are what the compiler turns into vector code.
#![allow(clippy::needless_range_loop)]

use glam::DVec3;
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub};

/// N lanes of f64.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct L<const N: usize>(pub [f64; N]);

/// N lanes of booleans.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct M<const N: usize>(pub [bool; N]);

macro_rules! binop {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<const N: usize> $tr for L<N> {
            type Output = L<N>;
            #[inline(always)]
            fn $f(self, o: L<N>) -> L<N> {
                let mut r = [0.0; N];
                for k in 0..N {
                    r[k] = self.0[k] $op o.0[k];
                }
                L(r)
            }
        }
    };
}
binop!(Add, add, +);
binop!(Sub, sub, -);
binop!(Mul, mul, *);
binop!(Div, div, /);

impl<const N: usize> Neg for L<N> {
    type Output = L<N>;
    #[inline(always)]
    fn neg(self) -> L<N> {
        L(self.0.map(|x| -x))
    }
}

impl<const N: usize> L<N> {
    /// All lanes equal to `x`.
    #[inline(always)]
    pub fn splat(x: f64) -> Self {
        L([x; N])
    }
    /// Element-wise square root.
    #[inline(always)]
    pub fn sqrt(self) -> Self {
        L(self.0.map(f64::sqrt))
    }
    /// Element-wise absolute value.
    #[inline(always)]
    pub fn abs(self) -> Self {
        L(self.0.map(f64::abs))
    }
    /// Lanes where self < o.
    #[inline(always)]
    pub fn lt(self, o: Self) -> M<N> {
        let mut r = [false; N];
        for k in 0..N {
            r[k] = self.0[k] < o.0[k];
        }
        M(r)
    }
    /// Lanes where self > o.
    #[inline(always)]
    pub fn gt(self, o: Self) -> M<N> {
        o.lt(self)
    }
    /// Lanes where self ≠ o.
    #[inline(always)]
    pub fn ne(self, o: Self) -> M<N> {
        let mut r = [false; N];
        for k in 0..N {
            r[k] = self.0[k] != o.0[k];
        }
        M(r)
    }
    /// The smaller of each pair, by comparison (a < b ? a : b).
    #[inline(always)]
    pub fn min(self, o: Self) -> Self {
        self.lt(o).select(self, o)
    }
}

impl<const N: usize> M<N> {
    /// Lane-wise choice: `a` where true, `b` where false.
    #[inline(always)]
    pub fn select(self, a: L<N>, b: L<N>) -> L<N> {
        let mut r = [0.0; N];
        for k in 0..N {
            r[k] = if self.0[k] { a.0[k] } else { b.0[k] };
        }
        L(r)
    }
    /// Lane-wise choice of vectors.
    #[inline(always)]
    pub fn select3(self, a: V3<N>, b: V3<N>) -> V3<N> {
        V3 { x: self.select(a.x, b.x), y: self.select(a.y, b.y), z: self.select(a.z, b.z) }
    }
    /// Lane-wise and.
    #[inline(always)]
    pub fn and(self, o: Self) -> Self {
        let mut r = [false; N];
        for k in 0..N {
            r[k] = self.0[k] && o.0[k];
        }
        M(r)
    }
    /// True if any lane is true.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.0.iter().any(|&b| b)
    }
}

/// N lanes of 3-vectors, stored by component.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct V3<const N: usize> {
    /// x components.
    pub x: L<N>,
    /// y components.
    pub y: L<N>,
    /// z components.
    pub z: L<N>,
}

impl<const N: usize> V3<N> {
    /// All lanes zero.
    pub const ZERO: Self = V3 { x: L([0.0; N]), y: L([0.0; N]), z: L([0.0; N]) };
    /// Gathers lanes from vectors.
    #[inline(always)]
    pub fn from_fn(f: impl Fn(usize) -> DVec3) -> Self {
        let mut v = Self::ZERO;
        for k in 0..N {
            let a = f(k);
            v.x.0[k] = a.x;
            v.y.0[k] = a.y;
            v.z.0[k] = a.z;
        }
        v
    }
    /// Lane `k` as a vector.
    #[inline(always)]
    pub fn lane(&self, k: usize) -> DVec3 {
        DVec3::new(self.x.0[k], self.y.0[k], self.z.0[k])
    }
    /// Dot product per lane.
    #[inline(always)]
    pub fn dot(self, o: Self) -> L<N> {
        self.x * o.x + self.y * o.y + self.z * o.z
    }
    /// Cross product per lane.
    #[inline(always)]
    pub fn cross(self, o: Self) -> Self {
        V3 { x: self.y * o.z - self.z * o.y, y: self.z * o.x - self.x * o.z, z: self.x * o.y - self.y * o.x }
    }
    /// Squared length per lane.
    #[inline(always)]
    pub fn length_squared(self) -> L<N> {
        self.dot(self)
    }
    /// Each lane scaled by the matching lane of `s`.
    #[inline(always)]
    pub fn scale(self, s: L<N>) -> Self {
        V3 { x: self.x * s, y: self.y * s, z: self.z * s }
    }
    /// Lanes where the vector is exactly zero.
    #[inline(always)]
    pub fn is_zero(self) -> M<N> {
        let z = L::splat(0.0);
        let mut r = [false; N];
        let (a, b, c) = (self.x.ne(z), self.y.ne(z), self.z.ne(z));
        for k in 0..N {
            r[k] = !(a.0[k] || b.0[k] || c.0[k]);
        }
        M(r)
    }
}

impl<const N: usize> Add for V3<N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        V3 { x: self.x + o.x, y: self.y + o.y, z: self.z + o.z }
    }
}

impl<const N: usize> AddAssign for V3<N> {
    #[inline(always)]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

impl<const N: usize> Sub for V3<N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        V3 { x: self.x - o.x, y: self.y - o.y, z: self.z - o.z }
    }
}

impl<const N: usize> Neg for V3<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        V3 { x: -self.x, y: -self.y, z: -self.z }
    }
}
