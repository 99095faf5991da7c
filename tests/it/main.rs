//! The workspace's one integration-test binary (one link on two cores, not twenty).

mod spec_errors;
mod reference;
mod guards;
mod golden;
mod validators;
