//! The workspace's one integration-test binary (one link on two cores, not twenty).

mod abi;
mod accuracy;
mod bindings;
mod brdf;
mod golden;
mod gpu;
mod guards;
mod preview;
mod reference;
mod spec_errors;
mod specialize;
mod textures;
mod validators;
