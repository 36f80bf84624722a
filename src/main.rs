//! `ejecta` command-line front end: parses arguments, calls the library, prints, sets the exit
//! code (0 success, 1 a physics gate or a run failed, 2 bad input or usage, 3 interrupted by a
//! signal with a checkpoint written; see `ejecta --help`).

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
