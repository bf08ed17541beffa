//! Warns when the workspace is built without `-C no-vectorize-slp`: `.cargo/config.toml` sets
//! it, but any `RUSTFLAGS` in the environment replaces that file's flags (cargo's rule), and
//! without it the renderer's benchmark scene renders about 7% slower (see that file).

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let flags = std::env::var("CARGO_ENCODED_RUSTFLAGS").unwrap_or_default();
    if !flags.split('\x1f').any(|f| f.contains("no-vectorize-slp")) {
        println!(
            "cargo:warning=built without `-C no-vectorize-slp` (RUSTFLAGS replaces \
             .cargo/config.toml's flags): rendering is about 7% slower; add it to RUSTFLAGS \
             for measurements"
        );
    }
}
