//! Compiles `proto/aad/v1/planner.proto` with protox (a pure-Rust protobuf compiler: no system
//! `protoc` needed) and generates the prost messages and the tonic service; writes the file
//! descriptor set for gRPC reflection.

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // Cargo's run-time variable, not `env!`: a build script's binary compiled for one checkout
    // may be reused for another that shares the target directory.
    let root = std::path::PathBuf::from(std::env::var("CARGO_MANIFEST_DIR")?).join("../../proto");
    let file = root.join("aad/v1/planner.proto");
    println!("cargo:rerun-if-changed={}", file.display());
    let fds = protox::compile([&file], [&root])?;
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR")?);
    std::fs::write(
        out.join("aad_v1_descriptor.bin"),
        prost::Message::encode_to_vec(&fds),
    )?;
    // Malformed messages are INVALID_ARGUMENT, not prost's INTERNAL (`wire::codec`).
    tonic_prost_build::configure()
        .codec_path("crate::codec::StrictCodec")
        .compile_fds(fds)?;
    Ok(())
}
