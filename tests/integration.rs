//! The one integration-test binary of ejecta (it links once, which matters on a 2-core machine).
//! Each module under tests/integration/ holds one family of tests.

mod integration {
    mod bad_input;
    mod beds;
    mod bench;
    mod cases;
    mod cli;
    pub mod common;
    mod cross_code;
    mod golden;
    mod report;
    mod runs;
    mod signals;
    mod slurm;
    mod sweep;
    mod validate;
    mod verify;
}
