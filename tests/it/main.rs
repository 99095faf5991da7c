//! The workspace's one integration-test binary (one link on two cores, not twenty).

mod abi;
mod accuracy;
mod bindings;
mod brdf;
mod consumers;
mod environment;
mod fog;
mod fuzz;
mod golden;
mod gpu;
mod guards;
mod half;
mod module_form;
mod preview;
mod ranges;
mod reference;
mod shapes;
mod spec_errors;
mod specialize;
mod textures;
mod trade;
mod uber;
mod validators;
mod variants;
