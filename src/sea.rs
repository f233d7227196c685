//! Ship motion from a sea state: wave spectra and response amplitude operators.
