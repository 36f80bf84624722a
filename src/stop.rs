//! A request to stop a long computation (an impact run, a bed preparation) at its next step,
//! leaving a checkpoint to continue from. The library never installs signal handlers: the
//! command-line front end does (`ejecta run`, `ejecta bed`) and makes the request from them; the
//! run's drive loop and the preparation's stage loops check it before every step.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A shared stop request: 0 while none was made, otherwise its cause, the number of the signal
/// that asked (or any other non-zero value, e.g. [`StopRequest::OTHER`]). Clones share the
/// request. The default request is never made unless someone holding a clone makes it.
#[derive(Clone, Debug, Default)]
pub struct StopRequest(Arc<AtomicUsize>);

impl StopRequest {
    /// A cause that is no signal (a request made by the program itself).
    pub const OTHER: usize = usize::MAX;

    /// A request not made yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Makes the request, with `cause` (a signal number, or [`StopRequest::OTHER`]; 0 is taken
    /// as [`StopRequest::OTHER`]).
    pub fn request(&self, cause: usize) {
        self.0.store(if cause == 0 { Self::OTHER } else { cause }, Ordering::SeqCst);
    }

    /// The cause, if the request was made.
    pub fn requested(&self) -> Option<usize> {
        match self.0.load(Ordering::Relaxed) {
            0 => None,
            c => Some(c),
        }
    }

    /// True if the request was made.
    pub fn is_requested(&self) -> bool {
        self.requested().is_some()
    }

    /// The shared cell, for a signal handler that stores the signal's number in it (e.g.
    /// `signal_hook::flag::register_usize(sig, request.cell(), sig as usize)`).
    pub fn cell(&self) -> Arc<AtomicUsize> {
        Arc::clone(&self.0)
    }

    /// Words for the cause, e.g. `SIGTERM`, `signal 40`, `a stop request`; `None` if no request
    /// was made.
    pub fn describe(&self) -> Option<String> {
        self.requested().map(describe_cause)
    }
}

/// Words for a stop cause: the signal's name (`SIGINT`), `signal N` for an unnamed signal, or
/// `a stop request`.
pub fn describe_cause(cause: usize) -> String {
    match i32::try_from(cause) {
        Ok(sig) if sig > 0 => {
            signal_hook::low_level::signal_name(sig).map(str::to_string).unwrap_or_else(|| format!("signal {sig}"))
        }
        _ => "a stop request".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_request_is_shared_by_clones_and_names_its_cause() {
        let a = StopRequest::new();
        let b = a.clone();
        assert!(!b.is_requested() && b.describe().is_none());
        a.cell().store(signal_hook::consts::SIGTERM as usize, Ordering::SeqCst);
        assert_eq!(b.describe().as_deref(), Some("SIGTERM"));
        b.request(0);
        assert_eq!(a.describe().as_deref(), Some("a stop request"));
        assert_eq!(describe_cause(signal_hook::consts::SIGUSR1 as usize), "SIGUSR1");
        assert!(!StopRequest::default().is_requested(), "a fresh default is never requested");
    }
}
