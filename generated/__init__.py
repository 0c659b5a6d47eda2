"""Code emitted by quadsym.derive for the bundled frames (kept in sync by a test)."""
