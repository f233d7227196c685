//! The MCAP step logger (see issue 4).
