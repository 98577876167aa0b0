// Keep the library loaded until the process exits: unloading a Rust cdylib while threads that
// called into it are still alive can crash at thread exit (rust-lang/rust issue 91979).
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
}
