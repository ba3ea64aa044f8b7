//! Whole-stack tests over real DDS on loopback live in `tests/`; this library holds their shared helpers.
