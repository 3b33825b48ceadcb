//! Elastic catenary (placeholder, being written).
