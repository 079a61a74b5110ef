//! Which `Host` values this server answers (DNS rebinding protection).

use std::net::{IpAddr, SocketAddr};

/// Which `Host` header values this server answers (DNS rebinding protection:
/// a page on `evil.example` that resolves its name to 127.0.0.1 sends
/// `Host: evil.example`, which a loopback server refuses).
#[derive(Debug, Clone)]
pub struct HostPolicy {
    port: u16,
    /// Host names or IP literals (lowercase, IPv6 in brackets) accepted with
    /// the bound port (or with no port when the bound port is 80).
    names: Vec<String>,
    /// `--allowed-host` entries: `name` (any port) or `name:port`.
    extra: Vec<(String, Option<u16>)>,
    /// Unspecified bind (0.0.0.0 / [::]): any IP literal is accepted, as no
    /// rebinding goes through a literal.
    any_ip_literal: bool,
}

fn split_host(h: &str) -> Option<(String, Option<u16>)> {
    let h = h.trim().to_ascii_lowercase();
    if h.is_empty() {
        return None;
    }
    if let Some(rest) = h.strip_prefix('[') {
        let (ip, after) = rest.split_once(']')?;
        let port = match after {
            "" => None,
            p => Some(p.strip_prefix(':')?.parse().ok()?),
        };
        return Some((format!("[{ip}]"), port));
    }
    match h.rsplit_once(':') {
        Some((name, port)) if !name.contains(':') => {
            Some((name.to_string(), Some(port.parse().ok()?)))
        }
        Some(_) => None, // an IPv6 literal without brackets is not a valid Host
        None => Some((h, None)),
    }
}

fn is_ip_literal(name: &str) -> bool {
    let bare = name.trim_start_matches('[').trim_end_matches(']');
    bare.parse::<IpAddr>().is_ok()
}

impl HostPolicy {
    pub fn new(bound: SocketAddr, allowed: &[String]) -> HostPolicy {
        let ip = bound.ip();
        let literal = match ip {
            IpAddr::V4(v4) => v4.to_string(),
            IpAddr::V6(v6) => format!("[{v6}]"),
        };
        let mut names = vec![literal];
        if ip.is_loopback() || ip.is_unspecified() {
            names.extend(["localhost", "127.0.0.1", "[::1]"].map(String::from));
        }
        let extra = allowed
            .iter()
            .filter_map(|a| split_host(a))
            .collect::<Vec<_>>();
        HostPolicy {
            port: bound.port(),
            names,
            extra,
            any_ip_literal: ip.is_unspecified(),
        }
    }

    /// Whether a request with this `Host` value is served.
    pub fn allows(&self, host: &str) -> bool {
        let Some((name, port)) = split_host(host) else {
            return false;
        };
        if self
            .extra
            .iter()
            .any(|(n, p)| *n == name && (p.is_none() || *p == port))
        {
            return true;
        }
        // Behind a port mapping (a container on 0.0.0.0) clients see another
        // port than the bound one; rebinding needs a name, never a port, so an
        // unspecified bind accepts its names and literals with any port.
        let port_ok = self.any_ip_literal || port.map_or(self.port == 80, |p| p == self.port);
        port_ok && (self.names.contains(&name) || (self.any_ip_literal && is_ip_literal(&name)))
    }
}
