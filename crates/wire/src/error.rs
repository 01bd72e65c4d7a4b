//! One table of error codes for both transports (after quickwit's): every error the API returns
//! has an [`ErrorCode`], which maps to an HTTP status and a gRPC code, a field when one is to
//! blame, and a lowercase message.

use crate::rest::{ErrorBody, ErrorDetail};

/// The kinds of API error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorCode {
    /// Malformed or out-of-range input (a field is named): HTTP 400 / 422, `INVALID_ARGUMENT`.
    InvalidArgument,
    /// JSON that does not parse or does not fit the schema: HTTP 400, `INVALID_ARGUMENT`.
    BadRequest,
    /// No or an unknown bearer token: HTTP 401, `UNAUTHENTICATED`.
    Unauthenticated,
    /// The token's role may not do this: HTTP 403, `PERMISSION_DENIED`.
    PermissionDenied,
    /// No such job or entry: HTTP 404, `NOT_FOUND`.
    NotFound,
    /// The body is larger than the limit: HTTP 413, `OUT_OF_RANGE`.
    PayloadTooLarge,
    /// A JSON body sent without `Content-Type: application/json`: HTTP 415,
    /// `INVALID_ARGUMENT`.
    UnsupportedMediaType,
    /// The request (its headers or body) did not arrive within the server's timeout: HTTP 408,
    /// `DEADLINE_EXCEEDED`.
    RequestTimeout,
    /// Too many requests in flight, or the server is starting or stopping: HTTP 503,
    /// `UNAVAILABLE`.
    Unavailable,
    /// The request's deadline passed: HTTP 504, `DEADLINE_EXCEEDED`.
    DeadlineExceeded,
    /// A bug or a broken database: HTTP 500, `INTERNAL`.
    Internal,
}

impl ErrorCode {
    /// Every code (for documentation and tests).
    pub const ALL: [ErrorCode; 11] = [
        ErrorCode::InvalidArgument,
        ErrorCode::BadRequest,
        ErrorCode::Unauthenticated,
        ErrorCode::PermissionDenied,
        ErrorCode::NotFound,
        ErrorCode::PayloadTooLarge,
        ErrorCode::UnsupportedMediaType,
        ErrorCode::RequestTimeout,
        ErrorCode::Unavailable,
        ErrorCode::DeadlineExceeded,
        ErrorCode::Internal,
    ];

    /// The name in error bodies.
    pub fn name(self) -> &'static str {
        match self {
            ErrorCode::InvalidArgument => "invalid_argument",
            ErrorCode::BadRequest => "bad_request",
            ErrorCode::Unauthenticated => "unauthenticated",
            ErrorCode::PermissionDenied => "permission_denied",
            ErrorCode::NotFound => "not_found",
            ErrorCode::PayloadTooLarge => "payload_too_large",
            ErrorCode::UnsupportedMediaType => "unsupported_media_type",
            ErrorCode::RequestTimeout => "request_timeout",
            ErrorCode::Unavailable => "unavailable",
            ErrorCode::DeadlineExceeded => "deadline_exceeded",
            ErrorCode::Internal => "internal",
        }
    }

    /// The HTTP status.
    pub fn http_status(self) -> u16 {
        match self {
            ErrorCode::InvalidArgument => 422,
            ErrorCode::BadRequest => 400,
            ErrorCode::Unauthenticated => 401,
            ErrorCode::PermissionDenied => 403,
            ErrorCode::NotFound => 404,
            ErrorCode::PayloadTooLarge => 413,
            ErrorCode::UnsupportedMediaType => 415,
            ErrorCode::RequestTimeout => 408,
            ErrorCode::Unavailable => 503,
            ErrorCode::DeadlineExceeded => 504,
            ErrorCode::Internal => 500,
        }
    }

    /// The gRPC status code.
    pub fn grpc_code(self) -> tonic::Code {
        match self {
            ErrorCode::InvalidArgument
            | ErrorCode::BadRequest
            | ErrorCode::UnsupportedMediaType => tonic::Code::InvalidArgument,
            ErrorCode::Unauthenticated => tonic::Code::Unauthenticated,
            ErrorCode::PermissionDenied => tonic::Code::PermissionDenied,
            ErrorCode::NotFound => tonic::Code::NotFound,
            // (What tonic itself answers for a message over the decoding limit.)
            ErrorCode::PayloadTooLarge => tonic::Code::OutOfRange,
            ErrorCode::Unavailable => tonic::Code::Unavailable,
            ErrorCode::DeadlineExceeded | ErrorCode::RequestTimeout => {
                tonic::Code::DeadlineExceeded
            }
            ErrorCode::Internal => tonic::Code::Internal,
        }
    }

    /// The code of a gRPC status (the inverse of [`ErrorCode::grpc_code`]; a code the server
    /// never sends, and `RESOURCE_EXHAUSTED` from a client-side limit, map to the nearest).
    pub fn from_grpc(code: tonic::Code) -> ErrorCode {
        match code {
            tonic::Code::InvalidArgument => ErrorCode::InvalidArgument,
            tonic::Code::Unauthenticated => ErrorCode::Unauthenticated,
            tonic::Code::PermissionDenied => ErrorCode::PermissionDenied,
            tonic::Code::NotFound => ErrorCode::NotFound,
            tonic::Code::ResourceExhausted | tonic::Code::OutOfRange => ErrorCode::PayloadTooLarge,
            tonic::Code::Unavailable => ErrorCode::Unavailable,
            tonic::Code::DeadlineExceeded => ErrorCode::DeadlineExceeded,
            _ => ErrorCode::Internal,
        }
    }

    /// The code of a name in an error body.
    pub fn from_name(name: &str) -> Option<ErrorCode> {
        ErrorCode::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// An API error: a code, the field to blame (a path such as `goal.orientation`), a message.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}{message}", field.as_ref().map(|f| format!("{f}: ")).unwrap_or_default())]
pub struct ApiError {
    /// The kind.
    pub code: ErrorCode,
    /// The field, if one is to blame.
    pub field: Option<String>,
    /// What is wrong, lowercase.
    pub message: String,
}

impl ApiError {
    /// Bad input in `field`.
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        ApiError {
            code: ErrorCode::InvalidArgument,
            field: Some(field.into()),
            message: message.into(),
        }
    }

    /// An error without a field.
    pub fn new(code: ErrorCode, message: impl Into<String>) -> Self {
        ApiError {
            code,
            field: None,
            message: message.into(),
        }
    }

    /// The error nested under `prefix` (`goal` + `orientation` → `goal.orientation`).
    pub fn under(mut self, prefix: &str) -> Self {
        self.field = Some(match self.field {
            Some(f) if f.starts_with('[') => format!("{prefix}{f}"),
            Some(f) => format!("{prefix}.{f}"),
            None => prefix.to_string(),
        });
        self
    }

    /// The JSON body.
    pub fn body(&self) -> ErrorBody {
        ErrorBody {
            error: ErrorDetail {
                code: self.code.name().into(),
                field: self.field.clone(),
                message: self.message.clone(),
                request_id: None,
            },
        }
    }

    /// The gRPC status (the message names the field).
    pub fn to_status(&self) -> tonic::Status {
        tonic::Status::new(self.code.grpc_code(), self.to_string())
    }

    /// Back from a gRPC status (the client's side of [`ApiError::to_status`]: the field is what
    /// precedes the first `": "` when it is one word).
    pub fn from_status(s: &tonic::Status) -> Self {
        let message = s.message().to_string();
        let field = message
            .split_once(": ")
            .map(|(f, _)| f.to_string())
            .filter(|f| !f.contains(' '));
        ApiError {
            code: ErrorCode::from_grpc(s.code()),
            field,
            message,
        }
    }

    /// Back from an error body (the client's side).
    pub fn from_body(b: &ErrorBody) -> Self {
        ApiError {
            code: ErrorCode::from_name(&b.error.code).unwrap_or(ErrorCode::Internal),
            field: b.error.field.clone(),
            message: b.error.message.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_code_has_a_unique_name_and_a_client_error_status_unless_it_is_the_servers() {
        let mut names: Vec<_> = ErrorCode::ALL.iter().map(|c| c.name()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), ErrorCode::ALL.len());
        for c in ErrorCode::ALL {
            assert_eq!(ErrorCode::from_name(c.name()), Some(c));
            let s = c.http_status();
            assert!((400..600).contains(&s));
            assert_eq!(
                s >= 500,
                matches!(
                    c,
                    ErrorCode::Unavailable | ErrorCode::DeadlineExceeded | ErrorCode::Internal
                )
            );
        }
        let e = ApiError::invalid("w", "not a unit quaternion")
            .under("orientation")
            .under("goal");
        assert_eq!(e.field.as_deref(), Some("goal.orientation.w"));
        assert_eq!(e.to_string(), "goal.orientation.w: not a unit quaternion");
        assert_eq!(e.to_status().code(), tonic::Code::InvalidArgument);
        for c in ErrorCode::ALL {
            let back = ErrorCode::from_grpc(c.grpc_code());
            // BadRequest and UnsupportedMediaType share INVALID_ARGUMENT with InvalidArgument,
            // RequestTimeout shares DEADLINE_EXCEEDED.
            assert!(
                back == c
                    || matches!(
                        (c, back),
                        (
                            ErrorCode::BadRequest | ErrorCode::UnsupportedMediaType,
                            ErrorCode::InvalidArgument
                        ) | (ErrorCode::RequestTimeout, ErrorCode::DeadlineExceeded)
                    )
            );
        }
        let back = ApiError::from_status(&e.to_status());
        assert_eq!(
            (back.code, back.field.as_deref()),
            (e.code, Some("goal.orientation.w"))
        );
    }
}
