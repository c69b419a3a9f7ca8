//! Every integration test, in one binary: each test binary links rerun again, and links are slow.

mod support;

mod browser;
mod claims;
mod cli;
mod docs;
mod errors;
mod generated;
mod hostile;
mod imu;
mod independent;
mod keys;
mod lesson_page;
mod lesson_snapshots;
mod math_properties;
mod mutations;
mod presenting;
mod recording;
mod serving;
mod site;
mod symbolic_products;
