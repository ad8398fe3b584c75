//! The command line's atomic write is the workspace's one: [`unseam_io::write_atomic`]
//! (temporary file in the target's folder, synced, renamed over the target; see that crate for
//! why it lives there). Its error converts into `anyhow::Error` at every `?`.

pub use unseam_io::write_atomic;
