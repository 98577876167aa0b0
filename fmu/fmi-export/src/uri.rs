//! fmuResourceLocation: the `file:` URI (RFC 8089) of the unpacked FMU's resources folder.
//!
//! Importers spell it differently: `file:///abs/path` (fmpy, fmuCheck, libcosim, with spaces
//! as `%20`), `file:////abs/path` (OMSimulator), `file:/abs/path` (older tools) and
//! `file://localhost/abs/path`. All of them are accepted here.

use crate::ExportError;
use std::path::PathBuf;

/// The local path a `file:` URI names, or a reason why it names none.
pub fn file_uri_to_path(uri: &str) -> Result<PathBuf, ExportError> {
    parse(uri).map_err(ExportError::ResourceLocation)
}

fn parse(uri: &str) -> Result<PathBuf, String> {
    let Some(rest) = uri
        .strip_prefix("file:")
        .or_else(|| uri.strip_prefix("FILE:"))
    else {
        return Err(format!("'{uri}' is not a file: URI"));
    };
    let rest = match rest.strip_prefix("//") {
        // An authority follows; only an empty one or localhost names this machine.
        Some(after) if after.starts_with('/') => after,
        Some(after) => match after.strip_prefix("localhost") {
            Some(path) if path.starts_with('/') => path,
            _ => return Err(format!("'{uri}' names a remote host")),
        },
        None => rest,
    };
    // OMSimulator's four slashes leave one too many.
    let rest = rest.trim_start_matches('/');
    if rest.is_empty() {
        return Err(format!("'{uri}' has no path"));
    }
    let decoded = percent_decode(&format!("/{rest}"))?;
    Ok(PathBuf::from(local_path(decoded)))
}

/// On Windows a URI path `/C:/dir` names the drive path `C:/dir` (RFC 8089 appendix E.2).
fn local_path(decoded: String) -> String {
    let bytes = decoded.as_bytes();
    let drive = bytes.len() >= 3
        && bytes[1].is_ascii_alphabetic()
        && bytes[2] == b':'
        && bytes.get(3).is_none_or(|&b| b == b'/' || b == b'\\');
    if cfg!(windows) && drive {
        decoded[1..].to_string()
    } else {
        decoded
    }
}

fn percent_decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("bad percent escape in '{text}'"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("'{text}' does not decode to UTF-8"))
}

#[cfg(test)]
mod tests {
    use super::file_uri_to_path;
    use std::path::Path;

    #[test]
    fn every_importer_spelling_gives_the_same_path() {
        for uri in [
            "file:///tmp/my%20fmu/resources",
            "file:////tmp/my fmu/resources",
            "file:/tmp/my%20fmu/resources",
            "file://localhost/tmp/my%20fmu/resources",
        ] {
            assert_eq!(
                file_uri_to_path(uri).unwrap(),
                Path::new("/tmp/my fmu/resources"),
                "{uri}"
            );
        }
    }

    #[test]
    fn foreign_and_broken_uris_are_refused() {
        for uri in [
            "http://x/y",
            "file://server/share",
            "file:///tmp/%zz",
            "file://",
            "",
        ] {
            assert!(file_uri_to_path(uri).is_err(), "{uri}");
        }
    }
}
