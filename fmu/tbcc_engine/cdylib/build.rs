// Keep the library loaded until the process exits: unloading a Rust cdylib while threads that
// called into it are still alive can crash at thread exit (rust-lang/rust issue 91979). The
// flag is an ELF linker option; Windows DLLs are not built with it.
fn main() {
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-z,nodelete");
    }
}
