//! The workspace's one integration-test binary (one link on two cores, not twenty).

mod abi;
mod golden;
mod guards;
mod reference;
mod spec_errors;
mod specialize;
mod validators;
