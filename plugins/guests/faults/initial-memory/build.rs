//! Declares 1 GiB of initial linear memory for the component's module.

fn main() {
    println!("cargo:rustc-link-arg=--initial-memory=1073741824");
}
