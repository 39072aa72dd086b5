//! Builds the C shim of the FMU callbacks (src/logger.c): the variadic fmi2CallbackLogger
//! cannot be written in stable Rust.

fn main() {
    println!("cargo:rerun-if-changed=src/logger.c");
    cc::Build::new()
        .file("src/logger.c")
        .warnings(true)
        .compile("railbridge_fmi2_callbacks");
}
