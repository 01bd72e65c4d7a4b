//! The planning server's API, shared by the server and the thin client: the gRPC messages and
//! service generated from `proto/aad/v1/planner.proto` ([`pb`]), the REST JSON bodies ([`rest`]),
//! the mapping between them ([`convert`]), the error-code table of both transports
//! ([`ErrorCode`]) and the outcome codes ([`outcome`]).
//!
//! **Architecture Invariant:** this crate knows no robot, geometry library or database: the
//! thin client depends on it and must stay free of parry3d and SQLite.

pub mod codec;
pub mod convert;
pub mod error;
pub mod outcome;
pub mod rest;

pub use error::{ApiError, ErrorCode};

/// The generated gRPC messages and service (package `aad.v1`).
#[allow(missing_docs, clippy::all, clippy::pedantic, clippy::unwrap_used)]
pub mod pb {
    tonic::include_proto!("aad.v1");
}

/// The encoded file descriptor set of `aad.v1`, for gRPC reflection.
pub const FILE_DESCRIPTOR_SET: &[u8] =
    include_bytes!(concat!(env!("OUT_DIR"), "/aad_v1_descriptor.bin"));
