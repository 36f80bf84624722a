//! Running a case on the native engine ([`native`]): the impact world, the step loop with its
//! stop rules, progress and checkpoints. The run directory it leaves behind is
//! [`crate::rundir`]'s, shared with the external engines.

pub mod native;
