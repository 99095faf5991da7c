//! The workspace's one integration-test binary (one link on two cores, not twenty).

mod golden;
mod guards;
mod reference;
mod spec_errors;
mod validators;
