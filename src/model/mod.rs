//! Contact-law constants, computed once in Rust for every engine: the damping coefficients from
//! restitution (S12 Eq. 15), the closed forms of the linear damped oscillator (contact duration,
//! peak overlap), pkdgrav's stiffness utility (`demparams`, S12 Eqs. 4–5) and the time step rule
//! (S12 Eqs. 36–39). See `docs/model.md` §3, §6 and §7.

mod damping;
pub mod pair;
mod stiffness;
pub mod yade;

pub use damping::{Oscillator, damping_coefficient, damping_prefactor, damping_ratio};
pub use pair::{Pair, PairConstants};
pub use stiffness::{StiffnessInput, StiffnessReport, stiffness_utility};
