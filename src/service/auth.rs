//! Who may do what: every request that writes (`POST`, `DELETE`) carries
//! `Authorization: Bearer <token>` with the token of `--token-file`; reading is open when the
//! service listens on a loopback address only, unless `--protect-reads`.

use super::error::{ApiError, ServiceError};
use axum::http::{header, Method, Request, StatusCode};
use std::path::Path;

/// The token: the token file's first line, trimmed.
pub fn read_token(path: &Path) -> Result<String, ServiceError> {
    let text = std::fs::read_to_string(path).map_err(|source| ServiceError::TokenFile {
        path: path.to_path_buf(),
        source,
    })?;
    let token = text.lines().next().unwrap_or("").trim().to_string();
    if token.is_empty() {
        return Err(ServiceError::EmptyToken {
            path: path.to_path_buf(),
        });
    }
    Ok(token)
}

/// What requests need the token.
#[derive(Debug, Clone)]
pub struct Access {
    pub token: String,
    /// Reads need the token too.
    pub protect_reads: bool,
}

impl Access {
    /// `Err(401)` when `req` needs the token and does not carry it.
    pub fn check<B>(&self, req: &Request<B>) -> Result<(), ApiError> {
        let writes = matches!(
            *req.method(),
            Method::POST | Method::DELETE | Method::PUT | Method::PATCH
        );
        if !writes && !self.protect_reads {
            return Ok(());
        }
        let given = req
            .headers()
            .get(header::AUTHORIZATION)
            .and_then(|v| v.to_str().ok())
            .and_then(|v| v.strip_prefix("Bearer "));
        match given {
            Some(t) if same(t.trim().as_bytes(), self.token.as_bytes()) => Ok(()),
            Some(_) => Err(ApiError::new(
                StatusCode::UNAUTHORIZED,
                "the bearer token is wrong",
            )),
            None => Err(ApiError::new(
                StatusCode::UNAUTHORIZED,
                "this request needs `Authorization: Bearer <token>` (the token of --token-file)",
            )),
        }
    }
}

/// Equal bytes, compared in a time that does not depend on where they differ.
fn same(a: &[u8], b: &[u8]) -> bool {
    a.len() == b.len() && a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn req(method: Method, auth: Option<&str>) -> Request<()> {
        let mut r = Request::builder().method(method).uri("/api/v1/ships");
        if let Some(a) = auth {
            r = r.header(header::AUTHORIZATION, a);
        }
        r.body(()).unwrap()
    }

    #[test]
    fn writes_need_the_token_and_reads_only_when_protected() {
        let open = Access {
            token: "s3cret".into(),
            protect_reads: false,
        };
        assert!(open.check(&req(Method::GET, None)).is_ok());
        assert_eq!(
            open.check(&req(Method::POST, None)).unwrap_err().status,
            StatusCode::UNAUTHORIZED
        );
        assert!(open
            .check(&req(Method::POST, Some("Bearer s3cret")))
            .is_ok());
        assert!(open
            .check(&req(Method::DELETE, Some("Bearer s3cre")))
            .is_err());
        assert!(open.check(&req(Method::DELETE, Some("s3cret"))).is_err());
        let closed = Access {
            protect_reads: true,
            ..open
        };
        assert!(closed.check(&req(Method::GET, None)).is_err());
        assert!(closed
            .check(&req(Method::GET, Some("Bearer s3cret")))
            .is_ok());
    }
}
