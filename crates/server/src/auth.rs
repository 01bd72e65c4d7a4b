//! Bearer tokens with roles: `robot` (plan, feedback), `fleet` (upload, scenes, jobs),
//! `operator` (stats, metrics). Tokens are compared in constant time (as SHA-256 digests, so the
//! time does not depend on the length either) and never logged. Without tokens the server binds
//! loopback addresses only (`aad-server` refuses others) and lets every caller do everything.

use std::collections::BTreeMap;
use std::path::Path;

use sha2::{Digest, Sha256};
use wire::{ApiError, ErrorCode};

/// What a token may do.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    /// Plan and report feedback.
    Robot,
    /// Upload Action Data and submit scenes.
    Fleet,
    /// Read statistics and metrics.
    Operator,
}

impl Role {
    fn name(self) -> &'static str {
        match self {
            Role::Robot => "robot",
            Role::Fleet => "fleet",
            Role::Operator => "operator",
        }
    }
}

/// The configured tokens (their digests).
#[derive(Clone, Default)]
pub struct Tokens {
    digests: Vec<([u8; 32], Role)>,
}

impl std::fmt::Debug for Tokens {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        // Never the tokens themselves.
        write!(f, "Tokens({} configured)", self.digests.len())
    }
}

fn digest(token: &str) -> [u8; 32] {
    Sha256::digest(token.as_bytes()).into()
}

/// Equality whose time does not depend on where the inputs differ.
fn constant_time_eq(a: &[u8; 32], b: &[u8; 32]) -> bool {
    a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

impl Tokens {
    /// Tokens from a TOML file: `robot = ["..."]`, `fleet = [...]`, `operator = [...]`.
    pub fn from_file(path: &Path) -> Result<Tokens, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let map: BTreeMap<Role, Vec<String>> =
            toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut t = Tokens::default();
        for (role, list) in map {
            for (i, token) in list.iter().enumerate() {
                if token.len() < 16 {
                    return Err(format!(
                        "{}: {}[{i}]: a token needs at least 16 characters",
                        path.display(),
                        role.name()
                    ));
                }
                t.digests.push((digest(token), role));
            }
        }
        Ok(t)
    }

    /// Tokens given directly (tests).
    pub fn new(list: &[(&str, Role)]) -> Tokens {
        Tokens {
            digests: list.iter().map(|(t, r)| (digest(t), *r)).collect(),
        }
    }

    /// Whether any token is configured.
    pub fn enabled(&self) -> bool {
        !self.digests.is_empty()
    }

    /// Checks an `Authorization` header value for `need`.
    pub fn authorize(&self, header: Option<&str>, need: Role) -> Result<(), ApiError> {
        if !self.enabled() {
            return Ok(());
        }
        let token = header
            .and_then(|h| h.strip_prefix("Bearer "))
            .ok_or_else(|| {
                ApiError::new(ErrorCode::Unauthenticated, "a bearer token is required")
            })?;
        let d = digest(token.trim());
        // Every configured token is compared, so the time does not tell which one matched.
        let mut roles = Vec::new();
        for (known, role) in &self.digests {
            if constant_time_eq(known, &d) {
                roles.push(*role);
            }
        }
        if roles.is_empty() {
            return Err(ApiError::new(
                ErrorCode::Unauthenticated,
                "unknown bearer token",
            ));
        }
        if roles.contains(&need) {
            Ok(())
        } else {
            Err(ApiError::new(
                ErrorCode::PermissionDenied,
                format!("this needs the {} role", need.name()),
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roles_are_checked_and_tokens_never_shown() {
        let t = Tokens::new(&[("robot-token-0123456789", Role::Robot)]);
        assert!(
            t.authorize(Some("Bearer robot-token-0123456789"), Role::Robot)
                .is_ok()
        );
        let e = t
            .authorize(Some("Bearer robot-token-0123456789"), Role::Operator)
            .unwrap_err();
        assert_eq!(e.code, ErrorCode::PermissionDenied);
        assert_eq!(
            t.authorize(None, Role::Robot).unwrap_err().code,
            ErrorCode::Unauthenticated
        );
        assert_eq!(
            t.authorize(Some("Bearer wrong-token-0123456789"), Role::Robot)
                .unwrap_err()
                .code,
            ErrorCode::Unauthenticated
        );
        assert!(!format!("{t:?}").contains("robot-token"));
        assert!(Tokens::default().authorize(None, Role::Operator).is_ok());
    }
}
