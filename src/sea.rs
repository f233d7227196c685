//! Ship motion from a sea state: wave spectra and response amplitude operators.
//!
//! (Issue 6: to be written.)
