//! SIGINT and SIGTERM: the output files being written are removed before the
//! process ends as the signal would end it, so that an interrupted write
//! leaves the old file as it was and no temporary file beside it.

use aeroflutter::report::output;
use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::iterator::Signals;

/// Starts a thread that waits for SIGINT or SIGTERM, removes the temporary
/// output files ([`output::remove_temporaries`]) and ends the process by the
/// signal's default action (the exit status a shell expects of it). Where
/// the handler cannot be installed the signals keep their default action.
pub(crate) fn clean_up_on_signals() {
    let Ok(mut signals) = Signals::new([SIGINT, SIGTERM]) else {
        return;
    };
    let _ = std::thread::Builder::new()
        .name("signals".into())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                output::remove_temporaries();
                let _ = signal_hook::low_level::emulate_default_handler(signal);
                // Only if the default action could not be restored.
                std::process::exit(128 + signal);
            }
        });
}
